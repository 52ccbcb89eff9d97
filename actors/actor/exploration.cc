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

std::vector<double> HashedActorEpsilons(const proto::ActorOptions& options, uint32_t actor_id) {
  // splitmix64's finaliser: neighbouring ids land far apart on the ladder.
  uint64_t z = actor_id + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  const double h = static_cast<double>(z >> 11) * 0x1.0p-53;
  std::vector<double> epsilons;
  for (int e = 0; e < options.num_envs(); ++e) {
    const double u = std::fmod(h + static_cast<double>(e) / options.num_envs(), 1.0);
    epsilons.push_back(std::pow(options.epsilon(), 1.0 + options.epsilon_alpha() * u));
  }
  return epsilons;
}

}  // namespace lsnav::actors
