#pragma once

#include <Eigen/Core>

#include <memory>
#include <vector>

#include "actors/slam/occupancy_grid.h"
#include "common/math/pose2.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::slam {

struct MatchResult {
  common::Pose2 pose;
  // H = sum J^T J of Hector's error 1 - M(S_i(xi)) at `pose` (at the last finest-level
  // iterate, within one converged step of it), on the finest level, in
  // world units (m, m, rad). Computed with per-metre map gradients, which is Hector's
  // cell-unit Hessian with its translational terms scaled by 1/r^2 and cross terms by 1/r.
  Eigen::Matrix3d map_gradient_hessian = Eigen::Matrix3d::Zero();
  int iterations = 0;
};

// Hector-style scan-to-map matching: a multi-resolution log-odds map built from the
// scans themselves (SLAM from scratch, no prior map), and Gauss-Newton on
// sum (1 - M(S_i(xi)))^2 from coarse to fine. Not thread-safe; one per environment.
class ScanMatcher {
 public:
  explicit ScanMatcher(const proto::ScanMatcherOptions& options);

  // Starts a fresh map centred on `pose` and integrates the first scan there.
  // `points` are the scan's hits in the robot frame.
  void Reset(const common::Pose2& pose, const std::vector<Eigen::Vector2d>& points);

  // Registers a scan against the map, starting from `guess`.
  MatchResult Match(const std::vector<Eigen::Vector2d>& points, const common::Pose2& guess) const;

  // Integrates the scan at `pose` if the pose has moved past the update thresholds since
  // the last integration; returns whether it did.
  bool MaybeUpdateMap(const std::vector<Eigen::Vector2d>& points, const common::Pose2& pose);

  const OccupancyGrid& level(int i) const { return *levels_[i]; }
  int num_levels() const { return static_cast<int>(levels_.size()); }

 private:
  void Integrate(const std::vector<Eigen::Vector2d>& points, const common::Pose2& pose);
  // Sum of squared residuals (1 - M)^2 of the scan at `pose` on one level.
  double Cost(const OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& points,
              const common::Pose2& pose) const;
  // One Gauss-Newton accumulation on a level: H and b of the linearised problem.
  void Accumulate(const OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& points,
                  const common::Pose2& pose, Eigen::Matrix3d* hessian, Eigen::Vector3d* gradient) const;

  const proto::ScanMatcherOptions options_;
  std::vector<std::unique_ptr<OccupancyGrid>> levels_;  // 0 is the finest
  common::Pose2 last_update_pose_;
  std::vector<Eigen::Vector2d> world_points_;           // scratch for Integrate()
  mutable std::vector<Eigen::Vector2d> sparse_points_;  // scratch for Match()
};

}  // namespace lsnav::actors::slam
