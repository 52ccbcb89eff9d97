#pragma once

namespace lsnav::actors {

// Ape-X's per-actor exploration ladder: explorer i of n uses epsilon^(1 + alpha i / (n - 1)),
// from epsilon itself down to nearly greedy (epsilon alone when n = 1).
double LadderEpsilon(double epsilon, double alpha, int index, int count);

}  // namespace lsnav::actors
