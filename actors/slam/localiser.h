#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "actors/slam/lost_detector.h"
#include "actors/slam/point_to_line.h"
#include "actors/slam/pose_covariance.h"
#include "actors/slam/scan_matcher.h"
#include "common/math/pose2.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::slam {

// What tools ask a Localiser for beyond what the agent needs; training asks for neither.
struct LocaliserInstruments {
  bool both_covariance_models = false;  // fill LocalisationEstimate::models
  bool timing = false;                  // fill last_timing() (four clock reads per scan)
  // Read wheel odometry on every scan, into LocalisationEstimate::odometry, even where
  // the config needs none: detectors compared beside the configured one may.
  bool odometry = false;
};

// Where the last Update()'s time went, in microseconds.
struct LocaliserTiming {
  double match_us = 0;
  double covariance_us = 0;
  double update_us = 0;  // 0 if the map was not updated
};

// Both covariance models of one scan, for the tools that compare them.
struct CovarianceModels {
  PoseCovariance map_gradient;
  PoseCovariance point_to_line;
};

struct LocalisationEstimate {
  common::Pose2 pose;             // what the agent is told
  common::Pose2 matched_pose;     // the scan matcher's estimate (= pose unless GROUND_TRUTH)
  PoseCovariance covariance;      // of the configured covariance_model
  std::optional<CovarianceModels> models;  // only with LocaliserInstruments::both_covariance_models
  double health_signal;           // the LOST detector's signal and its decision
  double health_score;
  bool lost;
  int num_points;                 // returns the matcher used
  OdometryStep odometry;          // the wheel odometry read for this scan (zero if none was read)
};

// The robot's only pose estimate: the scan matcher run on every raw scan, plus eq. 7's
// covariance of the configured model (the other only if asked for), and the LOST
// detector fed from both. With pose_source GROUND_TRUTH the matcher and the detector
// still run (so the signal is still recorded) but the true pose is reported: this is the
// one place that substitution happens. Not thread-safe; one per environment.
class Localiser {
 public:
  Localiser(const proto::LocalisationOptions& options, const proto::LidarOptions& lidar, uint64_t seed,
            LocaliserInstruments instruments = {});

  // A new episode: a fresh map at the spawn pose (the robot knows where it starts).
  LocalisationEstimate Reset(const common::Pose2& spawn, const std::vector<float>& scan);

  // The next raw scan. `true_pose` is read only to simulate wheel odometry (for
  // odometry_prior, the detector's WHEEL_ODOMETRY process noise or its
  // ODOMETRY_DISAGREEMENT signal) and by the
  // GROUND_TRUTH source; the matcher never sees it.
  LocalisationEstimate Update(const std::vector<float>& scan, const common::Pose2& true_pose);

  const ScanMatcher& matcher() const { return matcher_; }
  const LostDetector& lost_detector() const { return detector_; }
  // Whether the last Update() integrated its scan into the map.
  bool map_updated() const { return map_updated_; }
  // Zero unless LocaliserInstruments::timing.
  const LocaliserTiming& last_timing() const { return timing_; }

 private:
  void ExtractPoints(const std::vector<float>& scan);
  // The point-to-line Hessian of the current scan at `pose`; a translation leaves it
  // unchanged, so the remapped pose shares it.
  void LinearisePointToLine(const common::Pose2& pose);
  LocalisationEstimate Estimate(const MatchResult& match, const common::Pose2& true_pose,
                                const OdometryStep& odometry);
  // Wheel odometry since the last scan, in the robot frame of the last scan: the true
  // motion with noise proportional to it.
  struct OdometryReading {
    Eigen::Vector2d body_delta;
    double turn;
  };
  OdometryReading ReadOdometry(const common::Pose2& true_pose);
  common::Pose2 Guess(const std::optional<OdometryReading>& odometry) const;

  const proto::LocalisationOptions options_;
  const proto::LidarOptions lidar_;
  const LocaliserInstruments instruments_;
  const bool needs_point_to_line_;  // for the covariance, the remapping or a comparison
  const bool needs_odometry_;       // for the prior, the detector or an instrument
  ScanMatcher matcher_;
  LostDetector detector_;
  std::mt19937_64 rng_;
  common::Pose2 estimate_;
  common::Pose2 last_true_pose_;
  bool map_updated_ = false;
  LocaliserTiming timing_;
  Eigen::Matrix3d point_to_line_hessian_ = Eigen::Matrix3d::Zero();
  std::vector<ScanPoint> scan_points_;
  std::vector<Eigen::Vector2d> points_;
  std::vector<Eigen::Vector2d> unit_;  // beam directions in the robot frame
};

}  // namespace lsnav::actors::slam
