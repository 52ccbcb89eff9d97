#pragma once

#include <vector>

#include "lsnav/proto/config.pb.h"

namespace lsnav::actors {

// Ape-X's per-actor exploration ladder: explorer i of n uses epsilon^(1 + alpha i / (n - 1)),
// from epsilon itself down to nearly greedy (epsilon alone when n = 1).
double LadderEpsilon(double epsilon, double alpha, int index, int count);

// The epsilons of actor `actor_index`'s num_envs environments, when `num_actors` actors
// share one ladder: environment e of actor a is explorer a * num_envs + e.
std::vector<double> ActorEpsilons(const proto::ActorOptions& options, int actor_index, int num_actors);

}  // namespace lsnav::actors
