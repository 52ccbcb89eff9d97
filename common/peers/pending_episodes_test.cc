#include "common/peers/pending_episodes.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace lsnav::common {
namespace {

using Clock = PendingEpisodes::Clock;
using std::chrono::seconds;

proto::EpisodeRecord Record(int steps) {
  proto::EpisodeRecord r;
  r.set_outcome(proto::SUCCESS);
  r.set_steps(steps);
  return r;
}

TEST(PendingEpisodes, RecordsWaitForTheirSessionThenLeaveInOrder) {
  PendingEpisodes pending(8, seconds(30));
  const auto t = Clock::now();
  const EpisodeOrigin actor{0, 11, 110}, forger{0, 11, 666};
  ASSERT_TRUE(pending.Add(actor, Record(1), t));
  ASSERT_TRUE(pending.Add(forger, Record(2), t));
  ASSERT_TRUE(pending.Add(actor, Record(3), t));
  std::set<uint64_t> vouched;
  auto vouch = [&](const EpisodeOrigin& o) { return vouched.count(o.participant) > 0; };
  std::vector<int> released;
  auto sink = [&](const EpisodeOrigin&, const proto::EpisodeRecord& r) { released.push_back(r.steps()); };
  EXPECT_EQ(pending.Release(vouch, sink, t + seconds(1)), 0);
  EXPECT_TRUE(released.empty());
  vouched.insert(110);  // the actor's first sequence was taken
  EXPECT_EQ(pending.Release(vouch, sink, t + seconds(2)), 0);
  EXPECT_EQ(released, std::vector<int>({1, 3}));
  EXPECT_EQ(pending.size(), 1u);
  // The forger's record is never vouched for: dropped once it has waited too long.
  EXPECT_EQ(pending.Release(vouch, sink, t + seconds(31)), 1);
  EXPECT_EQ(pending.size(), 0u);
  EXPECT_EQ(released.size(), 2u);
}

TEST(PendingEpisodes, AFloodIsBoundedByCapacity) {
  PendingEpisodes pending(4, seconds(30));
  const auto t = Clock::now();
  int accepted = 0;
  for (int i = 0; i < 300; ++i) accepted += pending.Add({0, 1, 2}, Record(i), t);
  EXPECT_EQ(accepted, 4);
  EXPECT_EQ(pending.size(), 4u);
}

}  // namespace
}  // namespace lsnav::common
