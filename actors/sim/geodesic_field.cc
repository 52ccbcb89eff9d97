#include "actors/sim/geodesic_field.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace lsnav::actors::sim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// A robot centre can sit in a cell that is not free (within its radius of a wall while
// touching it) or a goal can lie just outside free space: two cells around still reach.
constexpr int kReach = 2;

// Calls `visit(index)` for every in-grid cell within kReach cells of `p`'s cell.
template <typename Visit>
void ForCellsAround(const ClearanceGrid& grid, const Eigen::Vector2d& p, Visit visit) {
  const int centre = grid.Index(p);
  if (centre < 0) return;
  const int cx = centre % grid.width(), cy = centre / grid.width();
  for (int y = cy - kReach; y <= cy + kReach; ++y) {
    for (int x = cx - kReach; x <= cx + kReach; ++x) {
      if (x >= 0 && y >= 0 && x < grid.width() && y < grid.height()) visit(y * grid.width() + x);
    }
  }
}

}  // namespace

GeodesicField::GeodesicField(const ClearanceGrid& grid, const Eigen::Vector2d& goal)
    : grid_(&grid), goal_(goal), distance_(static_cast<size_t>(grid.width()) * grid.height(), kInf) {
  using Entry = std::pair<float, int>;  // (distance, cell)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  ForCellsAround(grid, goal, [&](int i) {
    if (!grid.FreeCell(i)) return;
    distance_[i] = static_cast<float>((grid.Centre(i) - goal).norm());
    open.push({distance_[i], i});
    goal_in_free_space_ = true;
  });
  const int* kDx = ClearanceGrid::kNeighbourDx;
  const int* kDy = ClearanceGrid::kNeighbourDy;
  const float straight = static_cast<float>(grid.cell_size());
  const float diagonal = static_cast<float>(grid.cell_size() * M_SQRT2);
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > distance_[i]) continue;  // a stale entry
    for (int n = 0; n < 8; ++n) {
      const int x = i % grid.width() + kDx[n], y = i / grid.width() + kDy[n];
      if (x < 0 || y < 0 || x >= grid.width() || y >= grid.height()) continue;
      const int j = y * grid.width() + x;
      const float next = d + (n < 4 ? straight : diagonal);
      if (grid.FreeCell(j) && next < distance_[j]) {
        distance_[j] = next;
        open.push({next, j});
      }
    }
  }
}

double GeodesicField::DistanceFrom(const Eigen::Vector2d& p) const {
  double best = std::numeric_limits<double>::infinity();
  if (grid_ == nullptr) return best;
  // Beside the goal the straight hop is the distance; through a cell centre it is longer.
  if (goal_in_free_space_ && (p - goal_).norm() <= kReach * grid_->cell_size()) {
    best = (p - goal_).norm();
  }
  ForCellsAround(*grid_, p, [&](int i) {
    if (std::isfinite(distance_[i])) best = std::min(best, distance_[i] + (grid_->Centre(i) - p).norm());
  });
  return best;
}

}  // namespace lsnav::actors::sim
