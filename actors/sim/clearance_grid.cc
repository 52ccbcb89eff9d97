#include "actors/sim/clearance_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace lsnav::actors::sim {
namespace {

constexpr const int* kDx = ClearanceGrid::kNeighbourDx;
constexpr const int* kDy = ClearanceGrid::kNeighbourDy;

}  // namespace

ClearanceGrid::ClearanceGrid(const MapGeometry& geometry, double clearance, double cell_size,
                             const Blocked& blocked)
    : cell_size_(cell_size) {
  const auto& bounds = geometry.map().bounds();
  origin_ = {bounds.min().x(), bounds.min().y()};
  width_ = static_cast<int>(std::ceil((bounds.max().x() - bounds.min().x()) / cell_size));
  height_ = static_cast<int>(std::ceil((bounds.max().y() - bounds.min().y()) / cell_size));
  component_.assign(static_cast<size_t>(width_) * height_, -1);

  // The cells within `clearance` of some wall: the test DistanceToNearestWall(c) <=
  // clearance makes, taken one segment at a time over the cells near it, so the cost is
  // the walls' area rather than every cell times every segment (a map load's largest
  // part: the sampler's 5 cm grid on `train` has 200,000 cells and 300 segments).
  std::vector<bool> near_wall(component_.size());
  for (const WallSegment& s : geometry.segments()) {
    const Eigen::Vector2d lo = s.a.cwiseMin(s.b).array() - clearance, hi = s.a.cwiseMax(s.b).array() + clearance;
    // The cells round the box, one more on each side (the distance test decides), clamped
    // to the grid before the cast so that a wall far outside it cannot overflow an int.
    const auto cell = [&](double v, double origin, int offset, int size) {
      return static_cast<int>(std::clamp(std::floor((v - origin) / cell_size) + offset, 0.0, size - 1.0));
    };
    const int x0 = cell(lo.x(), origin_.x(), -1, width_), x1 = cell(hi.x(), origin_.x(), 1, width_);
    const int y0 = cell(lo.y(), origin_.y(), -1, height_), y1 = cell(hi.y(), origin_.y(), 1, height_);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const int i = y * width_ + x;
        if (!near_wall[i] && PointSegmentDistance(Centre(i), s.a, s.b) <= clearance) near_wall[i] = true;
      }
    }
  }
  std::vector<bool> free(component_.size());
  for (int i = 0; i < width_ * height_; ++i) {
    const Eigen::Vector2d c = Centre(i);
    free[i] = !near_wall[i] && geometry.InBounds(c) && !geometry.InsideSolid(c) && (blocked == nullptr || !blocked(c));
  }
  int next = 0;
  for (int seed = 0; seed < width_ * height_; ++seed) {
    if (!free[seed] || component_[seed] >= 0) continue;
    std::queue<int> open;
    open.push(seed);
    component_[seed] = next;
    while (!open.empty()) {
      const int i = open.front();
      open.pop();
      for (int n = 0; n < 8; ++n) {
        const int x = i % width_ + kDx[n], y = i / width_ + kDy[n];
        if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
        const int j = y * width_ + x;
        if (free[j] && component_[j] < 0) {
          component_[j] = next;
          open.push(j);
        }
      }
    }
    ++next;
  }
}

int ClearanceGrid::Index(const Eigen::Vector2d& p) const {
  const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_size_));
  const int y = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_size_));
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return -1;
  return y * width_ + x;
}

Eigen::Vector2d ClearanceGrid::Centre(int index) const {
  return origin_ + cell_size_ * Eigen::Vector2d(index % width_ + 0.5, index / width_ + 0.5);
}

bool ClearanceGrid::Free(const Eigen::Vector2d& p) const { return Component(p) >= 0; }

int ClearanceGrid::Component(const Eigen::Vector2d& p) const {
  const int i = Index(p);
  return i < 0 ? -1 : component_[i];
}

double ClearanceGrid::Search(int source, int target, std::vector<int>* parent) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (source < 0 || target < 0 || component_[source] < 0 || component_[source] != component_[target]) {
    return kInf;
  }
  std::vector<double> cost(component_.size(), kInf);
  if (parent != nullptr) parent->assign(component_.size(), -1);
  // A*, with the octile distance (exact on an obstacle-free 8-connected grid) as heuristic.
  const int tx = target % width_, ty = target / width_;
  auto heuristic = [&](int i) {
    const int dx = std::abs(i % width_ - tx), dy = std::abs(i / width_ - ty);
    return cell_size_ * (std::max(dx, dy) + (M_SQRT2 - 1) * std::min(dx, dy));
  };
  using Entry = std::pair<double, int>;  // (cost + heuristic, cell)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[source] = 0;
  open.push({heuristic(source), source});
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    if (i == target) break;
    if (f > cost[i] + heuristic(i) + 1e-9) continue;  // a stale entry
    for (int n = 0; n < 8; ++n) {
      const int x = i % width_ + kDx[n], y = i / width_ + kDy[n];
      if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
      const int j = y * width_ + x;
      if (component_[j] < 0) continue;
      const double step = (n < 4 ? 1.0 : M_SQRT2) * cell_size_;
      if (cost[i] + step < cost[j]) {
        cost[j] = cost[i] + step;
        if (parent != nullptr) (*parent)[j] = i;
        open.push({cost[j] + heuristic(j), j});
      }
    }
  }
  // The endpoints' offsets from their cell centres are below a cell; the grid path stands.
  return cost[target];
}

double ClearanceGrid::ShortestPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  return Search(Index(from), Index(to), nullptr);
}

std::vector<Eigen::Vector2d> ClearanceGrid::ShortestPathCells(const Eigen::Vector2d& from,
                                                              const Eigen::Vector2d& to) const {
  std::vector<int> parent;
  const int source = Index(from), target = Index(to);
  if (!std::isfinite(Search(source, target, &parent))) return {};
  std::vector<Eigen::Vector2d> cells;
  for (int i = target; i >= 0; i = i == source ? -1 : parent[i]) cells.push_back(Centre(i));
  std::reverse(cells.begin(), cells.end());
  return cells;
}

}  // namespace lsnav::actors::sim
