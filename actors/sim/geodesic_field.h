#pragma once

#include <Eigen/Core>

#include <vector>

#include "actors/sim/clearance_grid.h"

namespace lsnav::actors::sim {

// Distance to one goal through a ClearanceGrid's free space, from anywhere: Dijkstra over
// 8-connected cells from the goal, read back as the best neighbouring cell's distance plus
// the straight hop to it, so the value changes smoothly as a robot moves within a cell.
// A shaping reward on it has no local minima behind walls, which a straight-line distance
// has wherever the goal lies beyond one. The grid must outlive the field.
class GeodesicField {
 public:
  GeodesicField() = default;
  GeodesicField(const ClearanceGrid& grid, const Eigen::Vector2d& goal);

  // Metres to the goal; +infinity where no free cell near `p` connects to it (outside the
  // map, inside a box, or in another component), or for a default-constructed field.
  double DistanceFrom(const Eigen::Vector2d& p) const;
  bool usable() const { return grid_ != nullptr; }

 private:
  const ClearanceGrid* grid_ = nullptr;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  bool goal_in_free_space_ = false;  // some free cell lies within reach of it
  std::vector<float> distance_;  // per cell, +infinity where unreachable
};

}  // namespace lsnav::actors::sim
