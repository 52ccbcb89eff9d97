#include "learner/training_curve.h"

#include <gtest/gtest.h>

#include <sstream>

#include "common/cli/json_output.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::learner {
namespace {

std::string Log(const std::vector<proto::Outcome>& outcomes) {
  std::string log;
  for (proto::Outcome outcome : outcomes) {
    proto::EpisodeRecord record;
    record.set_outcome(outcome);
    log += common::ToJson(record) + "\n";
  }
  return log;
}

TEST(TrainingCurve, RatesAreOverTheLastHundredAndFailuresCountLostAndFalseArrivals) {
  // 100 collisions, then 50 episodes alternating success / LOST / FALSE_ARRIVAL / success / collision.
  std::vector<proto::Outcome> outcomes(100, proto::COLLISION);
  const proto::Outcome cycle[] = {proto::SUCCESS, proto::LOST, proto::FALSE_ARRIVAL, proto::SUCCESS, proto::COLLISION};
  for (int i = 0; i < 50; ++i) outcomes.push_back(cycle[i % 5]);
  std::istringstream log(Log(outcomes) + "{\"outcome\": \"SUCC");  // a line cut by a kill
  const TrainingCurve curve = ReadTrainingCurve(log, "seed 1");
  ASSERT_EQ(curve.episodes.size(), 150u);
  EXPECT_EQ(curve.episodes.back(), 150);
  EXPECT_DOUBLE_EQ(curve.success[99], 0.0);
  EXPECT_DOUBLE_EQ(curve.success.back(), 20.0 / 100);          // 2 of every 5 of the last 50
  EXPECT_DOUBLE_EQ(curve.localisation_failure.back(), 20.0 / 100);
  EXPECT_DOUBLE_EQ(curve.success[0], 0.0);                      // a partial window before the 100th
  EXPECT_DOUBLE_EQ(curve.localisation_failure[101], 1.0 / 100);
}

TEST(TrainingCurve, ALongRunIsThinnedAndKeepsItsLastPoint) {
  std::vector<proto::Outcome> outcomes(2500, proto::COLLISION);
  outcomes.back() = proto::SUCCESS;
  std::istringstream log(Log(outcomes));
  const TrainingCurve curve = ReadTrainingCurve(log, "long", 1000);
  EXPECT_LE(curve.episodes.size(), 1000u);
  EXPECT_EQ(curve.episodes.back(), 2500);
  EXPECT_DOUBLE_EQ(curve.success.back(), 0.01);
}

TEST(TrainingCurve, EachRunIsOneSeriesInBothPanels) {
  std::istringstream a(Log({proto::SUCCESS, proto::LOST})), b(Log({proto::COLLISION}));
  const std::string svg = RenderTrainingCurves({ReadTrainingCurve(a, "seed 1"), ReadTrainingCurve(b, "seed 2")}, "t");
  size_t polylines = 0;
  for (size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++polylines;
  EXPECT_EQ(polylines, 4u);
  EXPECT_NE(svg.find("localisation failure"), std::string::npos);
  EXPECT_NE(svg.find(">seed 2<"), std::string::npos);
}

}  // namespace
}  // namespace lsnav::learner
