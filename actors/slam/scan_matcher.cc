#include "actors/slam/scan_matcher.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace lsnav::actors::slam {

ScanMatcher::ScanMatcher(const proto::ScanMatcherOptions& options) : options_(options) {
  for (int i = 0; i < options.num_levels(); ++i) {
    levels_.push_back(std::make_unique<OccupancyGrid>(options.cell_size_m() * (1 << i),
                                                      options.map_size_m(), options.p_free(),
                                                      options.p_occupied()));
  }
}

void ScanMatcher::Reset(const common::Pose2& pose, const std::vector<Eigen::Vector2d>& points) {
  for (auto& level : levels_) level->Reset(pose.position());
  Integrate(points, pose);
}

void ScanMatcher::Integrate(const std::vector<Eigen::Vector2d>& points, const common::Pose2& pose) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  world_points_.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    world_points_[i] = pose.position() + Eigen::Vector2d(c * points[i].x() - s * points[i].y(),
                                                         s * points[i].x() + c * points[i].y());
  }
  for (auto& level : levels_) level->Update(pose.position(), world_points_);
  last_update_pose_ = pose;
}

bool ScanMatcher::MaybeUpdateMap(const std::vector<Eigen::Vector2d>& points, const common::Pose2& pose) {
  const double moved = (pose.position() - last_update_pose_.position()).norm();
  const double turned = std::abs(common::NormalizeAngle(pose.theta - last_update_pose_.theta));
  if (moved < options_.map_update_distance_m() && turned < options_.map_update_angle_rad()) return false;
  Integrate(points, pose);
  return true;
}

void ScanMatcher::Accumulate(const OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& points,
                             const common::Pose2& pose, Eigen::Matrix3d* hessian,
                             Eigen::Vector3d* gradient) const {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  hessian->setZero();
  gradient->setZero();
  Eigen::Vector2d dm;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d world = pose.position() + Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    const double m = grid.Interpolate(world, &dm);
    const double dm_dtheta = dm.x() * (-s * p.x() - c * p.y()) + dm.y() * (c * p.x() - s * p.y());
    const Eigen::Vector3d j(dm.x(), dm.y(), dm_dtheta);
    *hessian += j * j.transpose();
    *gradient += j * (1.0 - m);
  }
}

double ScanMatcher::Cost(const OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& points,
                         const common::Pose2& pose) const {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  Eigen::Vector2d unused;
  double cost = 0;
  for (const Eigen::Vector2d& p : points) {
    const double r = 1.0 - grid.Interpolate(pose.position() + Eigen::Vector2d(c * p.x() - s * p.y(),
                                                                               s * p.x() + c * p.y()),
                                            &unused);
    cost += r * r;
  }
  return cost;
}

MatchResult ScanMatcher::Match(const std::vector<Eigen::Vector2d>& points, const common::Pose2& guess) const {
  MatchResult result;
  result.pose = guess;
  if (options_.rotation_search_rad() > 0) {
    const OccupancyGrid& coarsest = *levels_.back();
    double best = Cost(coarsest, points, guess);
    const int steps = static_cast<int>(options_.rotation_search_rad() / options_.rotation_search_step_rad());
    for (int k = -steps; k <= steps; ++k) {
      if (k == 0) continue;
      common::Pose2 candidate = guess;
      candidate.theta = common::NormalizeAngle(guess.theta + k * options_.rotation_search_step_rad());
      const double cost = Cost(coarsest, points, candidate);
      if (cost < best) {
        best = cost;
        result.pose = candidate;
      }
    }
  }
  Eigen::Matrix3d hessian;
  Eigen::Vector3d gradient;
  for (int level = num_levels() - 1; level >= 0; --level) {
    const int iterations = level == 0 ? options_.fine_iterations() : options_.coarse_iterations();
    for (int it = 0; it < iterations; ++it) {
      Accumulate(*levels_[level], points, result.pose, &hessian, &gradient);
      const Eigen::LDLT<Eigen::Matrix3d> ldlt(hessian);
      if (ldlt.info() != Eigen::Success) break;
      Eigen::Vector3d step = ldlt.solve(gradient);
      if (!step.allFinite()) break;
      // Clamps keep one bad linearisation from throwing the estimate across the map.
      const double translation = step.head<2>().norm();
      if (translation > options_.max_translation_step_m()) {
        step.head<2>() *= options_.max_translation_step_m() / translation;
      }
      step.z() = std::clamp(step.z(), -options_.max_angle_step_rad(), options_.max_angle_step_rad());
      result.pose.x += step.x();
      result.pose.y += step.y();
      result.pose.theta = common::NormalizeAngle(result.pose.theta + step.z());
      ++result.iterations;
    }
  }
  Accumulate(*levels_[0], points, result.pose, &result.map_gradient_hessian, &gradient);
  return result;
}

}  // namespace lsnav::actors::slam
