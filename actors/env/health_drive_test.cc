#include "actors/env/health_drive.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/config/experiment_config.h"

namespace lsnav::actors::env {
namespace {

constexpr int kSettlingScans = 10;

// A candidate built with the configured detector's own options must score the scans as
// the configured detector did: the comparison feeds each candidate what the Localiser fed
// its own, whichever source moves the filter's process noise.
void ExpectTheConfiguredFilterReproduced(proto::ProcessNoiseSource source) {
  proto::ExperimentConfig config;
  std::string error;
  ASSERT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, {}, &config, &error)) << error;
  proto::LostDetectorOptions& detector = *config.mutable_localisation()->mutable_lost_detector();
  ASSERT_EQ(detector.signal(), proto::FILTERED_WORST_STD);
  ASSERT_EQ(detector.process_noise_m2_per_m(), 1e-3);  // the candidate "filter_q1e-3_gated"
  ASSERT_GT(detector.odometry_gate_m(), 0);             // at the configured gate
  detector.set_process_noise_source(source);
  const std::vector<HealthCandidate> candidates = StandardCandidates(detector);
  size_t same = candidates.size();
  for (size_t c = 0; c < candidates.size(); ++c) {
    if (candidates[c].name == "filter_q1e-3_gated") same = c;
  }
  ASSERT_LT(same, candidates.size());

  HealthDriveOptions options;
  options.drivers = {"scripted"};
  options.trajectories = 2;
  HealthDataset dataset;
  ASSERT_TRUE(DriveForHealth(config, "room_corridor", candidates, options, &dataset, &error)) << error;
  ASSERT_GT(dataset.configured_scores.size(), 100u);
  ASSERT_EQ(dataset.candidate_scores[same].size(), dataset.configured_scores.size());
  // The Localiser's detector also took the spawn scan, which the candidates never see;
  // that difference fades within a few scans (1e-9 relative after five).
  int compared = 0;
  int since_start = 0;
  for (size_t i = 0; i < dataset.configured_scores.size(); ++i) {
    since_start = i > 0 && dataset.scans[i].trajectory == dataset.scans[i - 1].trajectory ? since_start + 1 : 0;
    if (since_start < kSettlingScans) continue;
    EXPECT_NEAR(dataset.candidate_scores[same][i], dataset.configured_scores[i], 1e-9 * dataset.configured_scores[i])
        << "scan " << i;
    ++compared;
  }
  EXPECT_GT(compared, 100);
  double longest = 0;
  for (const slam::LabelledScan& scan : dataset.scans) longest = std::max(longest, scan.travel_m);
  EXPECT_GT(longest, 1.0);  // it drove, so either source moved the filter
}

TEST(DriveForHealth, TheCandidateWithTheConfiguredOptionsReproducesItsScoresFollowingTheEstimate) {
  ExpectTheConfiguredFilterReproduced(proto::ESTIMATED_MOTION);
}

TEST(DriveForHealth, TheCandidateWithTheConfiguredOptionsReproducesItsScoresFollowingWheelOdometry) {
  ExpectTheConfiguredFilterReproduced(proto::WHEEL_ODOMETRY);
}

}  // namespace
}  // namespace lsnav::actors::env
