#include "actors/actor/exploration.h"

#include <cmath>

namespace lsnav::actors {

double LadderEpsilon(double epsilon, double alpha, int index, int count) {
  if (count <= 1) return epsilon;
  return std::pow(epsilon, 1.0 + alpha * index / (count - 1));
}

std::vector<double> ActorEpsilons(const proto::ActorOptions& options, int actor_index, int num_actors) {
  std::vector<double> epsilons;
  const int count = options.num_envs() * num_actors;
  for (int e = 0; e < options.num_envs(); ++e) {
    epsilons.push_back(LadderEpsilon(options.epsilon(), options.epsilon_alpha(),
                                     actor_index * options.num_envs() + e, count));
  }
  return epsilons;
}

}  // namespace lsnav::actors
