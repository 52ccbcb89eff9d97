#include "actors/actor/exploration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace lsnav::actors {
namespace {

proto::ActorOptions Options(int num_envs) {
  proto::ActorOptions options;
  options.set_num_envs(num_envs);
  options.set_epsilon(0.4);
  options.set_epsilon_alpha(7);
  return options;
}

// The rung u of an epsilon on the ladder epsilon^(1 + alpha u).
double Rung(double e, const proto::ActorOptions& o) {
  return (std::log(e) / std::log(o.epsilon()) - 1) / o.epsilon_alpha();
}

TEST(Exploration, TheKnownCountLadderRunsFromEpsilonToNearlyGreedy) {
  const proto::ActorOptions options = Options(2);
  const std::vector<double> first = ActorEpsilons(options, 0, 2);
  const std::vector<double> last = ActorEpsilons(options, 1, 2);
  EXPECT_DOUBLE_EQ(first[0], 0.4);
  EXPECT_NEAR(last[1], std::pow(0.4, 8), 1e-12);
  EXPECT_GT(first[1], last[0]);
}

TEST(Exploration, AHashedActorSpreadsItsEnvironmentsEvenlyOverTheLadder) {
  const proto::ActorOptions options = Options(4);
  std::vector<double> rungs;
  for (double e : HashedActorEpsilons(options, 12345)) rungs.push_back(Rung(e, options));
  std::sort(rungs.begin(), rungs.end());
  for (double u : rungs) {
    EXPECT_GE(u, -1e-9);
    EXPECT_LT(u, 1);
  }
  for (size_t i = 1; i < rungs.size(); ++i) EXPECT_NEAR(rungs[i] - rungs[i - 1], 0.25, 1e-9);
  EXPECT_EQ(HashedActorEpsilons(options, 12345), HashedActorEpsilons(options, 12345));  // deterministic
}

TEST(Exploration, ManyHashedActorsFillTheLadderUniformly) {
  // One environment each, as the worst case: 400 actors with consecutive ids.
  const proto::ActorOptions options = Options(1);
  int buckets[4] = {0, 0, 0, 0};
  for (uint32_t id = 0; id < 400; ++id) {
    const double u = Rung(HashedActorEpsilons(options, id)[0], options);
    ++buckets[std::clamp(static_cast<int>(u * 4), 0, 3)];
  }
  for (int count : buckets) EXPECT_NEAR(count, 100, 30);  // about 3 standard deviations
}

}  // namespace
}  // namespace lsnav::actors
