// `lsnav eval` on a model a short training run wrote: the JSON's shape, one row per
// scenario, determinism for a seed, a map by path, and one clear line for a network the
// environment cannot feed.
#include <gtest/gtest.h>
#include <google/protobuf/util/json_util.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lsnav/proto/episode.pb.h"
#include "tests/run_process.h"
#include "tests/temp_path.h"

namespace {

using lsnav::tests::Execute;

class Eval : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new std::string(lsnav::tests::TempPath("eval_run"));
    std::filesystem::remove_all(*run_);
    const auto train = Execute(std::string(LSNAV_BIN) + " train --inprocess --map open_room --updates 20 --minutes 2 --out " +
                               *run_ + " --set replay.min_size_to_sample=50");
    ASSERT_EQ(train.exit_code, 0) << train.out;
  }
  static void TearDownTestSuite() { delete run_; }

  static lsnav::tests::ProcessResult Run(const std::string& args) {
    return Execute(std::string(LSNAV_BIN) + " eval --checkpoint " + *run_ + "/model.pt " + args);
  }
  static lsnav::proto::RolloutSummary Json(const std::string& args) {
    const auto run = Run("--json " + args);
    EXPECT_EQ(run.exit_code, 0) << run.out;
    lsnav::proto::RolloutSummary summary;
    EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(run.out, &summary).ok()) << run.out;
    return summary;
  }
  static std::string* run_;
};
std::string* Eval::run_ = nullptr;

void ExpectInside(double rate, const lsnav::proto::Interval& ci, const char* what) {
  EXPECT_LE(ci.low(), rate) << what;
  EXPECT_GE(ci.high(), rate) << what;
  EXPECT_LT(ci.low(), ci.high()) << what;
}

TEST_F(Eval, PrintsRolloutsShapeWithIntervalsAndTheModelsProvenance) {
  const auto run = Run("--json --map open_room --episodes 4 --seed 3");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  for (const char* key : {"\"episodes\":4", "\"rates\":{", "\"spl\":", "\"mean_steps\":", "\"unsafe_entry_rate\":",
                          "\"mean_path_length_m\":", "\"ci95\":{", "\"success\":{\"low\":", "\"policy_commit\":\"",
                          "\"policy_config_hash\":\""}) {
    EXPECT_NE(run.out.find(key), std::string::npos) << key << " in " << run.out;
  }
  const auto s = Json("--map open_room --episodes 4 --seed 3");
  const auto& r = s.rates();
  EXPECT_NEAR(r.success() + r.collision() + r.lost() + r.false_arrival() + r.timeout(), 1.0, 1e-9);
  ExpectInside(r.success(), s.ci95().success(), "success");
  ExpectInside(r.collision(), s.ci95().collision(), "collision");
  ExpectInside(s.localisation_failure_rate(), s.ci95().localisation_failure(), "localisation failure");
  EXPECT_DOUBLE_EQ(s.localisation_failure_rate(), r.lost() + r.false_arrival());
}

TEST_F(Eval, IsDeterministicForASeedAndTakesAMapByPath) {
  const auto a = Run("--json --map open_room --episodes 3 --seed 5");
  const auto b = Run("--json --map configs/maps/open_room.textproto --episodes 3 --seed 5");
  ASSERT_EQ(a.exit_code, 0) << a.out;
  EXPECT_EQ(a.out, b.out);
  const auto explore = Run("--json --map open_room --episodes 3 --seed 5 --epsilon 1");
  ASSERT_EQ(explore.exit_code, 0) << explore.out;
  EXPECT_NE(a.out, explore.out);  // --epsilon is not ignored
  EXPECT_EQ(explore.out, Run("--json --map open_room --episodes 3 --seed 5 --epsilon 1").out);
}

TEST_F(Eval, ScenarioAllGivesOneRowPerScenarioAndDrawsBothTrajectories) {
  const std::string svg = lsnav::tests::TempPath("eval_corridor.svg");
  const auto s = Json("--map corridor --scenario all --episodes 4 --svg " + svg);
  ASSERT_GE(s.scenarios_size(), 2);
  int episodes = 0;
  for (const auto& row : s.scenarios()) {
    EXPECT_FALSE(row.scenario().empty());
    episodes += row.summary().episodes();
  }
  EXPECT_EQ(episodes, 4);
  std::stringstream text;
  text << std::ifstream(svg).rdbuf();
  EXPECT_NE(text.str().find("class=\"estimate\""), std::string::npos);
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
}

TEST_F(Eval, ANetworkTheEnvironmentCannotFeedIsOneClearLine) {
  const auto run = Run("--map open_room --episodes 1 --set lidar.num_beams=36 --set network.input_size=38");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(lsnav::tests::CountLines(run.out), 1) << run.out;
  EXPECT_NE(run.out.find("model.pt: its network takes 74 inputs"), std::string::npos) << run.out;
  const auto missing = Execute(std::string(LSNAV_BIN) + " eval --checkpoint /nonexistent/model.pt --map open_room");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_EQ(missing.out.rfind("/nonexistent/model.pt: ", 0), 0u) << missing.out;
}

// The shipped model (models/full.pt, README "Shipped model") evaluated with the README's
// command gives the README's figures, exactly: evaluation is deterministic for a seed.
TEST(ShippedModel, TheReadmesEvaluationCommandGivesTheReadmesFigures) {
  const auto run = Execute(std::string(LSNAV_BIN) +
                           " eval --checkpoint models/full.pt --map configs/maps/train.textproto --episodes 200 --seed 7 --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  lsnav::proto::RolloutSummary s;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(run.out, &s).ok()) << run.out;
  EXPECT_EQ(s.episodes(), 200);
  EXPECT_EQ(std::lround(200 * s.rates().success()), 176);  // 88.0%
  EXPECT_EQ(std::lround(200 * s.localisation_failure_rate()), 10);  // 5.0%: LOST 6, false arrivals 4
  // Issue 14's must-show 6.
  EXPECT_GE(s.rates().success(), 0.85);
  EXPECT_LE(s.rates().lost() + s.rates().false_arrival(), 0.06);
  // Built while only docs/ had uncommitted changes (README, "Shipped model").
  EXPECT_EQ(s.policy_commit(), "85530e6765dc4747dc714d9e1b40702bdac75e2b-dirty");
}

}  // namespace
