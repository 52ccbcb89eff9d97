#include "actors/slam/lost_detector.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace lsnav::actors::slam {
namespace {

Eigen::Matrix3d Symmetric(const Eigen::Matrix3d& m) {
  const Eigen::Matrix3d s = 0.5 * (m + m.transpose());
  return s.allFinite() ? s : Eigen::Matrix3d::Zero();
}

}  // namespace

double WorstPositionStd(const Eigen::Matrix3d& covariance) {
  // The larger eigenvalue of a symmetric 2x2 block, in closed form.
  const double a = covariance(0, 0), b = 0.5 * (covariance(0, 1) + covariance(1, 0)), d = covariance(1, 1);
  const double largest = 0.5 * (a + d) + std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  return std::sqrt(std::max(largest, 0.0));
}

LostDetector::LostDetector(const proto::LostDetectorOptions& options, double sigma)
    : options_(options),
      sigma2_(sigma * sigma),
      window_(static_cast<size_t>(std::max(1, options.persistence_n())), 0.0),
      strays_(static_cast<size_t>(std::max(1, options.odometry_window_scans())), Eigen::Vector2d::Zero()) {
  Reset({});
}

void LostDetector::Reset(const common::Pose2& spawn) {
  filter_covariance_ = options_.initial_variance() * Eigen::Matrix3d::Identity();
  last_estimate_ = spawn;
  std::fill(window_.begin(), window_.end(), 0.0);
  std::fill(strays_.begin(), strays_.end(), Eigen::Vector2d::Zero());
  next_stray_ = 0;
  next_ = 0;
  filled_ = 0;
  signal_ = 0;
  score_ = 0;
  disagreement_ = 0;
}

double LostDetector::ScanSignal(const PoseCovariance& scan) {
  switch (options_.signal()) {
    case proto::DET_C: return scan.det;
    case proto::WORST_STD: return WorstPositionStd(CovarianceMatrix(scan));
    case proto::FILTERED_WORST_STD: {
      // Information form: the prior's information plus this scan's, H / (2 sigma^2).
      const Eigen::Matrix3d prior = filter_covariance_.inverse();
      filter_covariance_ = (prior + Symmetric(scan.hessian) / (2 * sigma2_)).inverse();
      return WorstPositionStd(filter_covariance_);
    }
    default: return 0;  // the config check rejects an unset signal
  }
}

double LostDetector::OdometryDisagreement(const common::Pose2& estimate, const OdometryStep& odometry) {
  // The odometry's step is turned into the world by the estimated heading it started
  // from: a corridor weakens the estimate's position along it, rarely its heading, so
  // the heading carries the odometry and the positions are compared.
  const double c = std::cos(last_estimate_.theta), s = std::sin(last_estimate_.theta);
  const Eigen::Vector2d& b = odometry.body_delta;
  const Eigen::Vector2d odometry_world(c * b.x() - s * b.y(), s * b.x() + c * b.y());
  strays_[next_stray_] = odometry_world - (estimate.position() - last_estimate_.position());
  // The largest stray over any run of scans ending now, newest first: a slide shows over
  // the scans it spans, and the matcher's jitter, back and forth, cancels over longer ones.
  double largest = 0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (size_t back = 0; back < strays_.size(); ++back) {
    sum += strays_[(next_stray_ + strays_.size() - back) % strays_.size()];
    largest = std::max(largest, sum.norm());
  }
  next_stray_ = (next_stray_ + 1) % strays_.size();
  return largest;
}

void LostDetector::Update(const PoseCovariance& scan, const common::Pose2& estimate, const OdometryStep& odometry) {
  if (options_.signal() == proto::FILTERED_WORST_STD) {
    const bool by_odometry = options_.process_noise_source() == proto::WHEEL_ODOMETRY;
    const double moved =
        by_odometry ? odometry.distance_m : (estimate.position() - last_estimate_.position()).norm();
    const double turned =
        by_odometry ? odometry.turn_rad : std::abs(common::NormalizeAngle(estimate.theta - last_estimate_.theta));
    const double floor = options_.process_noise_floor();
    filter_covariance_.diagonal() += Eigen::Vector3d(options_.process_noise_m2_per_m() * moved + floor,
                                                     options_.process_noise_m2_per_m() * moved + floor,
                                                     options_.process_noise_rad2_per_rad() * turned + floor);
  }
  const bool by_disagreement = options_.signal() == proto::ODOMETRY_DISAGREEMENT;
  if (by_disagreement || options_.odometry_gate_m() > 0) disagreement_ = OdometryDisagreement(estimate, odometry);
  signal_ = by_disagreement ? disagreement_ : ScanSignal(scan);
  last_estimate_ = estimate;
  if (!std::isfinite(signal_)) signal_ = std::numeric_limits<double>::max();

  window_[next_] = signal_;
  next_ = (next_ + 1) % window_.size();
  filled_ = std::min(filled_ + 1, window_.size());
  const size_t k = static_cast<size_t>(std::max(1, options_.persistence_k()));
  if (window_.size() == 1) {
    score_ = signal_;
  } else if (filled_ < k) {
    score_ = 0;  // fewer than k scans yet: cannot be k of n (every signal is >= 0)
  } else {
    scratch_.assign(window_.begin(), window_.begin() + static_cast<long>(filled_));
    std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<long>(k - 1), scratch_.end(),
                     std::greater<>());
    score_ = scratch_[k - 1];
  }
  if (options_.odometry_gate_m() > 0 && disagreement_ < options_.odometry_gate_m()) score_ = 0;
}

}  // namespace lsnav::actors::slam
