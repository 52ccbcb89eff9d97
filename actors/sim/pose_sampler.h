#pragma once

#include <Eigen/Core>

#include <random>
#include <string>
#include <vector>

#include "actors/sim/clearance_grid.h"
#include "common/math/pose2.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::sim {

// Draws random start poses and goals in free space: clear of walls by the robot radius
// plus a margin, in the map's SPAWN (start) and GOAL regions when it has any, reachable
// from each other, and at least min_start_goal_distance_m apart. Deterministic for a
// given generator state; the grid is built once, so sampling is cheap.
class PoseSampler {
 public:
  static constexpr double kCellSize = 0.05;  // metres: the grid starts and goals are drawn from

  PoseSampler(const proto::SamplerOptions& options, double robot_radius_m,
              const MapGeometry& geometry);

  // Returns false if no valid pair was found within a bounded number of draws.
  bool Sample(std::mt19937_64* rng, common::Pose2* start, Eigen::Vector2d* goal) const;

  // Why no start and goal can be drawn on this map (no free space where starts or goals
  // are drawn, or none far enough apart and connected), or "" if they can.
  std::string Problem() const;

  const ClearanceGrid& grid() const { return grid_; }
  const proto::SamplerOptions& options() const { return options_; }

  // The cells starts and goals are drawn from, and one point drawn uniformly within them
  // (check it with Clear: the jitter may leave the cell's clearance).
  const std::vector<Eigen::Vector2d>& start_cells() const { return start_cells_; }
  const std::vector<Eigen::Vector2d>& goal_cells() const { return goal_cells_; }
  Eigen::Vector2d Draw(const std::vector<Eigen::Vector2d>& cells, std::mt19937_64* rng) const;
  // Whether a robot fits at `p` with the sampler's margin, outside every solid box.
  bool Clear(const Eigen::Vector2d& p) const;

 private:

  const proto::SamplerOptions options_;
  const MapGeometry& geometry_;
  double clearance_;
  ClearanceGrid grid_;
  std::vector<Eigen::Vector2d> start_cells_;
  std::vector<Eigen::Vector2d> goal_cells_;
};

}  // namespace lsnav::actors::sim
