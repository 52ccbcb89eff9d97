#include "actors/slam/detection_metrics.h"

#include <gtest/gtest.h>

namespace lsnav::actors::slam {
namespace {

// One trajectory, 10 cm per scan: 100 negative scans (10 m), a degrading stretch of 20
// positive scans whose error grows 1 cm per scan from scan 100, then 20 negative scans.
std::vector<LabelledScan> Trajectory(int id) {
  std::vector<LabelledScan> scans;
  for (int i = 0; i < 140; ++i) {
    LabelledScan s;
    s.trajectory = id;
    s.travel_m = 0.1 * i;
    s.error_m = i < 100 ? 0.02 : 0.02 + 0.01 * std::min(i - 100, 20);
    s.label = i >= 100 && i < 120 ? DriftLabel::kPositive : DriftLabel::kNegative;
    scans.push_back(s);
  }
  return scans;
}

std::vector<bool> FlagRange(size_t n, std::initializer_list<std::pair<int, int>> ranges) {
  std::vector<bool> flags(n, false);
  for (auto [a, b] : ranges) {
    for (int i = a; i < b; ++i) flags[i] = true;
  }
  return flags;
}

TEST(DetectionMetrics, AFlagThreeScansIntoTheStretchIsCaughtInTime) {
  const auto scans = Trajectory(0);
  const DetectionCounts c = CountDetections(scans, FlagRange(scans.size(), {{103, 125}}), 0.05);
  EXPECT_EQ(c.stretches, 1);
  EXPECT_EQ(c.caught_in_time, 1);  // 3 cm grown at scan 103: before 5 cm
  ASSERT_EQ(c.detection_delays_m.size(), 1u);
  EXPECT_NEAR(c.detection_delays_m[0], 0.3, 1e-9);
  EXPECT_EQ(c.false_alarms, 0);  // the flagged run starts on a positive scan
  EXPECT_EQ(c.onsets, 1);
  EXPECT_EQ(c.justified_onsets, 1);
  EXPECT_EQ(c.trajectories_with_unjustified_onset, 0);
}

TEST(DetectionMetrics, AFlagAfterFiveCentimetresIsLate) {
  const auto scans = Trajectory(0);
  const DetectionCounts c = CountDetections(scans, FlagRange(scans.size(), {{106, 110}}), 0.05);
  EXPECT_EQ(c.caught_in_time, 0);
  ASSERT_EQ(c.detection_delays_m.size(), 1u);  // detected, but late
  EXPECT_NEAR(c.detection_delays_m[0], 0.6, 1e-9);
}

TEST(DetectionMetrics, AnEarlyWarningThatLastsIntoTheStretchCountsAndIsAFalseAlarmOnset) {
  const auto scans = Trajectory(0);
  // Flagged from scan 95 (negative travel) through the stretch.
  const DetectionCounts c = CountDetections(scans, FlagRange(scans.size(), {{95, 120}}), 0.05);
  EXPECT_EQ(c.caught_in_time, 1);
  EXPECT_EQ(c.false_alarms, 1);
}

TEST(DetectionMetrics, FalseAlarmsAreOnsetsPer100mOfNegativeTravel) {
  std::vector<LabelledScan> scans = Trajectory(0), second = Trajectory(1);
  scans.insert(scans.end(), second.begin(), second.end());
  // Three separate runs on negative travel in the first trajectory, one in the second.
  std::vector<bool> flags = FlagRange(scans.size(), {{10, 12}, {20, 21}, {30, 40}, {140 + 50, 140 + 52}});
  const DetectionCounts c = CountDetections(scans, flags, 0.05);
  EXPECT_EQ(c.false_alarms, 4);
  EXPECT_EQ(c.trajectories_with_unjustified_onset, 2);
  // Negative travel: scans 1-99 and 120-139 of each (the first scan of each adds no travel).
  EXPECT_NEAR(c.negative_travel_m, 2 * (99 + 20) * 0.1, 1e-9);
  EXPECT_NEAR(c.FalseAlarmsPer100m(), 400.0 / (2 * 11.9), 1e-9);
  EXPECT_EQ(c.stretches, 2);
  EXPECT_EQ(c.caught_in_time, 0);
}

TEST(DetectionMetrics, OnsetsAreJudgedByBothReadingsOfTheLabel) {
  std::vector<LabelledScan> scans = Trajectory(0);
  // Scans 90-99 are unlabelled by the end-point reading but positive by the peak one.
  for (LabelledScan& s : scans) s.peak_label = s.label;
  for (int i = 90; i < 100; ++i) {
    scans[i].label = DriftLabel::kUnlabelled;
    scans[i].peak_label = DriftLabel::kPositive;
  }
  // Onsets at 92 (unlabelled / peak-positive), 105 (positive by both), 130 (negative).
  const DetectionCounts c = CountDetections(scans, FlagRange(scans.size(), {{92, 95}, {105, 110}, {130, 131}}), 0.05);
  EXPECT_EQ(c.onsets, 3);
  EXPECT_EQ(c.justified_onsets, 1);
  EXPECT_EQ(c.peak_justified_onsets, 2);
  EXPECT_EQ(c.trajectories_with_unjustified_onset, 1);
  EXPECT_EQ(c.trajectories_with_peak_unjustified_onset, 1);
}

TEST(DetectionMetrics, ChooseThresholdStaysQuietOnNegativeTravelAndCatchesTheStretch) {
  auto scans = Trajectory(0);
  std::vector<double> scores(scans.size(), 0.01);
  scores[50] = 0.5;  // one spike on ordinary travel: one false alarm in 11.9 m
  for (int i = 101; i < 120; ++i) scores[i] = 1.0;
  const ThresholdChoice choice = ChooseThreshold(scans, scores, 1.0, 0.05, 200);
  EXPECT_GT(choice.threshold, 0.5);
  EXPECT_LE(choice.threshold, 1.0);
  EXPECT_EQ(choice.counts.false_alarms, 0);
  EXPECT_EQ(choice.counts.caught_in_time, 1);
}

TEST(DetectionMetrics, UnlabelledScansSplitStretchesButNotEvents) {
  auto scans = Trajectory(0);
  for (int i = 104; i < 110; i += 2) scans[i].label = DriftLabel::kUnlabelled;  // label noise
  const DetectionCounts late = CountDetections(scans, FlagRange(scans.size(), {{108, 125}}), 0.05);
  // Runs 100-103, 105, 107, 109-119: all but the first are flagged in time (by 108 and 109).
  EXPECT_EQ(late.stretches, 4);
  EXPECT_EQ(late.caught_in_time, 3);
  EXPECT_EQ(late.events, 1);
  EXPECT_EQ(late.events_caught_in_time, 0);  // 8 cm grown since the event began
}

TEST(DetectionMetrics, RocAucCountsTiesAsHalf) {
  EXPECT_DOUBLE_EQ(RocAuc({2, 3}, {1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(RocAuc({1}, {1}), 0.5);
  EXPECT_DOUBLE_EQ(RocAuc({0}, {1, 2}), 0.0);
}

}  // namespace
}  // namespace lsnav::actors::slam
