#pragma once

#include <Eigen/Core>

#include <vector>

#include "actors/slam/pose_covariance.h"
#include "common/math/pose2.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::slam {

// How far the robot went between two scans, by wheel odometry.
struct OdometryStep {
  double distance_m = 0;
  double turn_rad = 0;  // absolute
  Eigen::Vector2d body_delta = Eigen::Vector2d::Zero();  // metres, in the robot frame of the last scan
};

// The one place that decides LOST (eq. 8's det C >= th, generalised). It turns each
// scan's matching Hessian into the configured localisation-health signal, keeps the
// state that signal needs (the information filter, the persistence window), and says
// whether localisation counts as failing. The environment, locdemo, calibration and
// the plots all ask it; none applies a threshold itself. Not thread-safe.
class LostDetector {
 public:
  /// sigma: metres, eq. 7's range noise
  LostDetector(const proto::LostDetectorOptions& options, double sigma);

  // A new episode: the robot knows its spawn pose.
  void Reset(const common::Pose2& spawn);
  // One scan: the covariance of its matching Hessian (the Localiser has already
  // decomposed it), the pose the matcher estimated and the wheel odometry since the last
  // scan. The filter's process noise follows the configured process_noise_source, one of
  // the two; never the truth.
  // No default for the odometry: a caller that forgot it would silently freeze a
  // WHEEL_ODOMETRY filter (calibrate's candidates once did).
  void Update(const PoseCovariance& scan, const common::Pose2& estimate, const OdometryStep& odometry);

  // The configured signal of the last scan, before persistence, in its own unit.
  double signal() const { return signal_; }
  // The score compared with the threshold: the persistence_k-th highest signal of the
  // last persistence_n scans (the signal itself with 1 of 1), or 0 while the odometry
  // gate is closed. score >= threshold is exactly "at least k of the last n scans at or
  // above the threshold, with the gate open", so a sweep over thresholds of this one
  // number gives the detector's whole ROC at its gate.
  double score() const { return score_; }
  // How far (metres) the estimate's motion has strayed from the wheel odometry's, the
  // largest over the runs of the last odometry_window_scans scans that end now
  // (ODOMETRY_DISAGREEMENT); 0 unless the signal or the gate needs it.
  double odometry_disagreement() const { return disagreement_; }
  bool lost() const { return score_ >= options_.threshold(); }

  const proto::LostDetectorOptions& options() const { return options_; }

 private:
  double ScanSignal(const PoseCovariance& scan);
  // ODOMETRY_DISAGREEMENT: this scan's stray joins the window (the oldest leaves), and
  // the largest stray over the runs of it that end now is returned.
  double OdometryDisagreement(const common::Pose2& estimate, const OdometryStep& odometry);

  const proto::LostDetectorOptions options_;
  const double sigma2_;
  Eigen::Matrix3d filter_covariance_;
  common::Pose2 last_estimate_;
  std::vector<double> window_;  // the last persistence_n signals, a ring
  std::vector<Eigen::Vector2d> strays_;  // the last odometry_window_scans strays, a ring
  size_t next_stray_ = 0;
  std::vector<double> scratch_;
  size_t next_ = 0;
  size_t filled_ = 0;
  double signal_ = 0;
  double score_ = 0;
  double disagreement_ = 0;
};

// sqrt of the largest eigenvalue of a covariance's 2x2 translation block (metres).
double WorstPositionStd(const Eigen::Matrix3d& covariance);

}  // namespace lsnav::actors::slam
