#include "actors/slam/localiser.h"

#include <chrono>
#include <cmath>

#include "actors/slam/degenerate_remap.h"
#include "actors/slam/point_to_line.h"

namespace lsnav::actors::slam {

Localiser::Localiser(const proto::LocalisationOptions& options, const proto::LidarOptions& lidar,
                     uint64_t seed, LocaliserInstruments instruments)
    : options_(options),
      lidar_(lidar),
      instruments_(instruments),
      needs_point_to_line_(options.covariance_model() == proto::POINT_TO_LINE ||
                           options.unobserved_direction_std_m() > 0 || instruments.both_covariance_models),
      needs_odometry_(options.odometry_prior() || instruments.odometry ||
                      options.lost_detector().process_noise_source() == proto::WHEEL_ODOMETRY ||
                      options.lost_detector().signal() == proto::ODOMETRY_DISAGREEMENT ||
                      options.lost_detector().odometry_gate_m() > 0),
      matcher_(options.scan_matcher()),
      detector_(options.lost_detector(), options.sigma_m()),
      rng_(seed),
      unit_(BeamDirections(lidar.num_samples())) {}

void Localiser::ExtractPoints(const std::vector<float>& scan) {
  ExtractScanPoints(scan, unit_, lidar_.range_min_m(), lidar_.range_max_m(), &scan_points_);
  points_.clear();
  for (const ScanPoint& p : scan_points_) points_.push_back(p.point);
}

LocalisationEstimate Localiser::Reset(const common::Pose2& spawn, const std::vector<float>& scan) {
  ExtractPoints(scan);
  matcher_.Reset(spawn, points_);
  estimate_ = spawn;
  last_true_pose_ = spawn;
  map_updated_ = true;
  detector_.Reset(spawn);
  const MatchResult match = matcher_.Match(points_, spawn);
  if (needs_point_to_line_) LinearisePointToLine(match.pose);
  return Estimate(match, spawn, {});
}

Localiser::OdometryReading Localiser::ReadOdometry(const common::Pose2& true_pose) {
  const double c = std::cos(last_true_pose_.theta), s = std::sin(last_true_pose_.theta);
  const Eigen::Vector2d world_delta = true_pose.position() - last_true_pose_.position();
  OdometryReading reading{{c * world_delta.x() + s * world_delta.y(), -s * world_delta.x() + c * world_delta.y()},
                          common::NormalizeAngle(true_pose.theta - last_true_pose_.theta)};
  std::normal_distribution<double> unit(0.0, 1.0);
  reading.body_delta *= 1 + options_.odometry().distance_noise_fraction() * unit(rng_);
  reading.turn *= 1 + options_.odometry().angle_noise_fraction() * unit(rng_);
  return reading;
}

common::Pose2 Localiser::Guess(const std::optional<OdometryReading>& odometry) const {
  if (!options_.odometry_prior()) return estimate_;
  // The odometry's motion composed onto the last estimate.
  const double ce = std::cos(estimate_.theta), se = std::sin(estimate_.theta);
  return {estimate_.x + ce * odometry->body_delta.x() - se * odometry->body_delta.y(),
          estimate_.y + se * odometry->body_delta.x() + ce * odometry->body_delta.y(),
          common::NormalizeAngle(estimate_.theta + odometry->turn)};
}

LocalisationEstimate Localiser::Update(const std::vector<float>& scan, const common::Pose2& true_pose) {
  using Clock = std::chrono::steady_clock;
  auto now = [this] { return instruments_.timing ? Clock::now() : Clock::time_point(); };
  auto micros = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::micro>(b - a).count();
  };
  const auto t0 = now();
  ExtractPoints(scan);
  std::optional<OdometryReading> odometry;
  if (needs_odometry_) odometry = ReadOdometry(true_pose);
  const common::Pose2 guess = Guess(odometry);
  MatchResult match = matcher_.Match(points_, guess);
  const auto t1 = now();
  if (needs_point_to_line_) {
    LinearisePointToLine(match.pose);
    match.pose = RemapUnobservedTranslation(guess, match.pose, point_to_line_hessian_, options_.sigma_m(),
                                            options_.unobserved_direction_std_m());
  }
  estimate_ = match.pose;
  last_true_pose_ = true_pose;
  const OdometryStep step =
      odometry ? OdometryStep{odometry->body_delta.norm(), std::abs(odometry->turn), odometry->body_delta}
               : OdometryStep{};
  const LocalisationEstimate estimate = Estimate(match, true_pose, step);
  const auto t2 = now();
  map_updated_ = matcher_.MaybeUpdateMap(points_, estimate_);
  const auto t3 = now();
  if (instruments_.timing) timing_ = {micros(t0, t1), micros(t1, t2), map_updated_ ? micros(t2, t3) : 0.0};
  return estimate;
}

void Localiser::LinearisePointToLine(const common::Pose2& pose) {
  const std::vector<Eigen::Vector2d> normals = EstimateNormals(scan_points_, options_.point_to_line_short_faces());
  point_to_line_hessian_ = PointToLineHessian(scan_points_, normals, pose);
}

LocalisationEstimate Localiser::Estimate(const MatchResult& match, const common::Pose2& true_pose,
                                         const OdometryStep& odometry) {
  const double sigma = options_.sigma_m();
  LocalisationEstimate estimate;
  estimate.pose = options_.pose_source() == proto::GROUND_TRUTH ? true_pose : match.pose;
  estimate.matched_pose = match.pose;
  if (instruments_.both_covariance_models) {
    estimate.models = CovarianceModels{CovarianceFromHessian(match.map_gradient_hessian, sigma),
                                       CovarianceFromHessian(point_to_line_hessian_, sigma)};
  }
  const bool use_map_gradient = options_.covariance_model() == proto::MAP_GRADIENT;
  if (estimate.models) {
    estimate.covariance = use_map_gradient ? estimate.models->map_gradient : estimate.models->point_to_line;
  } else {
    estimate.covariance = CovarianceFromHessian(use_map_gradient ? match.map_gradient_hessian : point_to_line_hessian_,
                                                sigma);
  }
  detector_.Update(estimate.covariance, match.pose, odometry);
  estimate.health_signal = detector_.signal();
  estimate.health_score = detector_.score();
  estimate.lost = detector_.lost();
  estimate.num_points = static_cast<int>(points_.size());
  estimate.odometry = odometry;
  return estimate;
}

}  // namespace lsnav::actors::slam
