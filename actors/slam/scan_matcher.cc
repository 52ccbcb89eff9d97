#include "actors/slam/scan_matcher.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace lsnav::actors::slam {
namespace {

// A level's iterations end early once a step moves less than this fraction of its cell
// (and turns less than kConvergedAngle): Gauss-Newton on a bilinear grid dithers below it.
constexpr double kConvergedCells = 0.05;
constexpr double kConvergedAngle = 2e-3;  // rad

}  // namespace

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
  // The six distinct entries of the symmetric H, summed as scalars: this loop is the
  // matcher's hot path.
  double hxx = 0, hxy = 0, hxt = 0, hyy = 0, hyt = 0, htt = 0, bx = 0, by = 0, bt = 0;
  Eigen::Vector2d dm;
  for (const Eigen::Vector2d& p : points) {
    const double rx = c * p.x() - s * p.y(), ry = s * p.x() + c * p.y();
    const double m = grid.Interpolate({pose.x + rx, pose.y + ry}, &dm);
    const double jt = -dm.x() * ry + dm.y() * rx;  // dM/dtheta
    const double r = 1.0 - m;
    hxx += dm.x() * dm.x();
    hxy += dm.x() * dm.y();
    hxt += dm.x() * jt;
    hyy += dm.y() * dm.y();
    hyt += dm.y() * jt;
    htt += jt * jt;
    bx += dm.x() * r;
    by += dm.y() * r;
    bt += jt * r;
  }
  *hessian << hxx, hxy, hxt, hxy, hyy, hyt, hxt, hyt, htt;
  *gradient << bx, by, bt;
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
    // A quarter of the points is enough to rank headings on the coarsest level.
    sparse_points_.clear();
    for (size_t i = 0; i < points.size(); i += 4) sparse_points_.push_back(points[i]);
    const OccupancyGrid& coarsest = *levels_.back();
    double best = Cost(coarsest, sparse_points_, guess);
    const int steps = static_cast<int>(options_.rotation_search_rad() / options_.rotation_search_step_rad());
    for (int k = -steps; k <= steps; ++k) {
      if (k == 0) continue;
      common::Pose2 candidate = guess;
      candidate.theta = common::NormalizeAngle(guess.theta + k * options_.rotation_search_step_rad());
      const double cost = Cost(coarsest, sparse_points_, candidate);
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
    // Coarse cells hold several neighbouring points each; every 2^level-th is enough there.
    const std::vector<Eigen::Vector2d>* level_points = &points;
    if (level > 0) {
      sparse_points_.clear();
      for (size_t i = 0; i < points.size(); i += 1u << level) sparse_points_.push_back(points[i]);
      level_points = &sparse_points_;
    }
    for (int it = 0; it < iterations; ++it) {
      Accumulate(*levels_[level], *level_points, result.pose, &hessian, &gradient);
      // The last finest-level Hessian was taken less than a converged step away from the
      // final pose: it stands for the Hessian there, without another pass.
      if (level == 0) result.map_gradient_hessian = hessian;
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
      if (translation < kConvergedCells * levels_[level]->cell_size() && std::abs(step.z()) < kConvergedAngle) break;
    }
  }
  return result;
}

}  // namespace lsnav::actors::slam
