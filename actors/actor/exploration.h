#pragma once

#include <cstdint>
#include <vector>

#include "lsnav/proto/config.pb.h"

namespace lsnav::actors {

// Ape-X's per-actor exploration ladder: explorer i of n uses epsilon^(1 + alpha i / (n - 1)),
// from epsilon itself down to nearly greedy (epsilon alone when n = 1).
double LadderEpsilon(double epsilon, double alpha, int index, int count);

// The epsilons of actor `actor_index`'s num_envs environments, when `num_actors` actors
// share one ladder: environment e of actor a is explorer a * num_envs + e.
std::vector<double> ActorEpsilons(const proto::ActorOptions& options, int actor_index, int num_actors);

// The same ladder when nobody knows how many actors there are (compose replicas, actors
// joining from other hosts): environment e sits at u_e = frac(h + e / num_envs) on it,
// epsilon^(1 + alpha u_e), with h in [0, 1) a hash of the actor id. One actor's
// environments are spread evenly over the ladder, and over many actors the rungs fill it
// uniformly, as the known-count ladder does, with no coordination.
std::vector<double> HashedActorEpsilons(const proto::ActorOptions& options, uint32_t actor_id);

}  // namespace lsnav::actors
