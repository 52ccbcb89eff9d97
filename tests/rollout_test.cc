// The localisation problem exists and is measured: on the corridor scenarios the
// goal-seeker ("shortest path strategy") fails with the scan-matcher pose and succeeds
// when told the true pose.
#include <gtest/gtest.h>
#include <google/protobuf/util/json_util.h>

#include "lsnav/proto/episode.pb.h"
#include "tests/run_process.h"

namespace {

using lsnav::tests::Execute;

lsnav::proto::RolloutSummary Rollout(const std::string& args) {
  const auto run = Execute(std::string(LSNAV_BIN) + " rollout --json " + args);
  EXPECT_EQ(run.exit_code, 0) << run.out;
  lsnav::proto::RolloutSummary summary;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(run.out, &summary).ok()) << run.out;
  return summary;
}

TEST(Rollout, GoalSeekerFailsInCorridorsWithTheScanMatcherPose) {
  const auto s = Rollout(
      "--map corridor --scenario all --episodes 20 --policy goal_seeker --pose scan_matcher "
      "--set env.lost_termination=false");
  EXPECT_EQ(s.episodes(), 20);
  EXPECT_LE(s.rates().success(), 0.5);
  EXPECT_EQ(s.unsafe_entry_rate(), 1.0);
  const auto& r = s.rates();
  EXPECT_NEAR(r.success() + r.collision() + r.lost() + r.false_arrival() + r.timeout(), 1.0, 1e-9);
}

TEST(Rollout, GoalSeekerSucceedsInCorridorsWithTheTruePose) {
  const auto s = Rollout(
      "--map corridor --scenario all --episodes 20 --policy goal_seeker --pose ground_truth "
      "--set env.lost_termination=false");
  EXPECT_GE(s.rates().success(), 0.8);
  EXPECT_GT(s.spl(), 0.7);
  // It wins through the 10 m corridor, so it reaches most of its length.
  EXPECT_EQ(s.unsafe_entry_rate(), 1.0);
  EXPECT_GT(s.median_unsafe_reach_m(), 9.0);
  EXPECT_LT(s.max_unsafe_reach_m(), 10.5);
}

// The corridor scenarios' detours are ~19.8 m: within the shipped 30 m an episode can
// drive, beyond the 16 m of 400 decisions. The true-pose goal-seeker wins through the
// corridor, so with 400 decisions its wins are all beyond the safe path's reach.
TEST(Rollout, SafePathReachFollowsTheDriveBudget) {
  const std::string args =
      "--map corridor --scenario all --episodes 8 --policy goal_seeker --pose ground_truth "
      "--set env.lost_termination=false";
  const auto shipped = Rollout(args);
  EXPECT_EQ(shipped.safe_path_within_reach_rate(), 1.0);
  EXPECT_EQ(shipped.success_within_reach(), shipped.rates().success());
  const auto short_budget = Rollout(args + " --set env.max_steps=400");
  EXPECT_EQ(short_budget.safe_path_within_reach_rate(), 0.0);
  EXPECT_GE(short_budget.success_beyond_reach(), 0.8);
  EXPECT_EQ(short_budget.success_beyond_reach(), short_budget.rates().success());
}

TEST(Rollout, JsonHasTheDocumentedShape) {
  const auto run = Execute(std::string(LSNAV_BIN) + " rollout --json --map open_room --episodes 2 --policy random");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  for (const char* key : {"\"episodes\":2", "\"rates\":{", "\"success\":", "\"collision\":", "\"lost\":",
                          "\"false_arrival\":", "\"timeout\":", "\"spl\":", "\"mean_steps\":",
                          "\"unsafe_entry_rate\":"}) {
    EXPECT_NE(run.out.find(key), std::string::npos) << key << " in " << run.out;
  }
}

TEST(Rollout, UnknownScenarioIsOneClearLine) {
  const auto run = Execute(std::string(LSNAV_BIN) + " rollout --map corridor --scenario nowhere");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(run.out, "--scenario: map 'corridor' has no scenario 'nowhere'\n");
}

}  // namespace
