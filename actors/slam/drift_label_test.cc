#include "actors/slam/drift_label.h"

#include <gtest/gtest.h>

namespace lsnav::actors::slam {
namespace {

// A hand-made drive, 10 cm of travel per scan: the error is flat for 3 m, then grows
// 1:1 with travel from 3.0 m (as in a featureless corridor), then freezes again.
struct Drive {
  std::vector<double> travel, error;
};

Drive CorridorDrive() {
  Drive d;
  for (int i = 0; i <= 80; ++i) {
    const double t = 0.1 * i;
    d.travel.push_back(t);
    d.error.push_back(t < 3.0 ? 0.02 : t < 5.0 ? 0.02 + (t - 3.0) : 2.02);
  }
  return d;
}

TEST(DriftLabel, PositiveAheadOfGrowthNegativeWhereFlatUnlabelledAtTheEdges) {
  const Drive d = CorridorDrive();
  const std::vector<DriftLabel> labels = LabelDrift(d.travel, d.error, {});
  ASSERT_EQ(labels.size(), d.travel.size());
  // At 0.0-1.4 m the horizon ends by 2.9 m, still flat: negative.
  for (int i = 0; i <= 14; ++i) EXPECT_EQ(labels[i], DriftLabel::kNegative) << i;
  // Scan 15 (1.5 m) sees 3.0 m, where growth has not begun: still flat, negative.
  EXPECT_EQ(labels[15], DriftLabel::kNegative);
  // Scan 16 (1.6 m) sees 3.1 m: +10 cm at the horizon, positive. From 1.6 m on the
  // error 1.5 m later is >= 5 cm higher, all the way to 4.9 m.
  for (int i = 16; i <= 49; ++i) EXPECT_EQ(labels[i], DriftLabel::kPositive) << i;
  // Scan 50 (5.0 m) on: frozen again, negative while a whole horizon is seen (6.5 m).
  for (int i = 50; i <= 65; ++i) EXPECT_EQ(labels[i], DriftLabel::kNegative) << i;
  // The last 1.5 m never see a whole horizon and did not grow: unlabelled.
  for (int i = 66; i <= 80; ++i) EXPECT_EQ(labels[i], DriftLabel::kUnlabelled) << i;
}

TEST(DriftLabel, GrowthBetweenOneAndFiveCentimetresIsUnlabelled) {
  std::vector<double> travel, error;
  for (int i = 0; i <= 40; ++i) {
    travel.push_back(0.1 * i);
    error.push_back(i < 20 ? 0.01 : 0.04);  // a 3 cm step at 2 m
  }
  const auto labels = LabelDrift(travel, error, {});
  EXPECT_EQ(labels[0], DriftLabel::kNegative);     // horizon 0-1.5 m: flat
  EXPECT_EQ(labels[10], DriftLabel::kUnlabelled);  // sees the 3 cm step
  EXPECT_EQ(labels[20], DriftLabel::kNegative);    // after it: flat
}

TEST(DriftLabel, ATransientBumpThatRecoversIsNotPositive) {
  std::vector<double> travel, error;
  for (int i = 0; i <= 40; ++i) {
    travel.push_back(0.1 * i);
    error.push_back(i >= 10 && i < 13 ? 0.09 : 0.02);  // 7 cm for 30 cm, then back
  }
  const auto labels = LabelDrift(travel, error, {});
  EXPECT_EQ(labels[5], DriftLabel::kUnlabelled);  // grew > 1 cm within the horizon, < 5 cm at its end
  EXPECT_EQ(labels[20], DriftLabel::kNegative);
}

TEST(DriftLabel, ThePeakReadingCallsABumpWithinTheHorizonPositive) {
  // The estimate jumps 20 cm off and back, as it does from scan to scan in a degenerate
  // corridor: the end-point reading leaves scan 5 unlabelled, the peak reading does not.
  std::vector<double> travel, error;
  for (int i = 0; i <= 40; ++i) {
    travel.push_back(0.1 * i);
    error.push_back(i == 12 ? 0.22 : 0.02);
  }
  DriftLabelOptions peak;
  peak.peak = true;
  EXPECT_EQ(LabelDrift(travel, error, {})[5], DriftLabel::kUnlabelled);
  const auto labels = LabelDrift(travel, error, peak);
  EXPECT_EQ(labels[5], DriftLabel::kPositive);
  EXPECT_EQ(labels[0], DriftLabel::kPositive);   // every horizon from 0 m sees it
  EXPECT_EQ(labels[12], DriftLabel::kNegative);  // the bump's own scan: the error only falls
  EXPECT_EQ(labels[20], DriftLabel::kNegative);  // after the bump: flat
}

TEST(DriftLabel, TurningOnTheSpotDoesNotAdvanceTheHorizon) {
  // 20 scans standing still while the error climbs 6 cm, then 4 m of travel.
  std::vector<double> travel, error;
  for (int i = 0; i < 20; ++i) travel.push_back(0.0), error.push_back(0.003 * i);
  for (int i = 1; i <= 40; ++i) travel.push_back(0.1 * i), error.push_back(0.06);
  const auto labels = LabelDrift(travel, error, {});
  EXPECT_EQ(labels[0], DriftLabel::kPositive);  // 1.5 m later the error is 5.7 cm higher
  EXPECT_EQ(labels[25], DriftLabel::kNegative);
}

TEST(DriftLabel, ATrajectoryThatEndsAfterGrowingIsPositiveAtItsEnd) {
  const std::vector<double> travel = {0.0, 0.1, 0.2, 0.3};
  const std::vector<double> error = {0.0, 0.02, 0.06, 0.3};
  const auto labels = LabelDrift(travel, error, {});
  EXPECT_EQ(labels[0], DriftLabel::kPositive);
  EXPECT_EQ(labels[1], DriftLabel::kPositive);
  EXPECT_EQ(labels[2], DriftLabel::kPositive);
  EXPECT_EQ(labels[3], DriftLabel::kUnlabelled);
}

}  // namespace
}  // namespace lsnav::actors::slam
