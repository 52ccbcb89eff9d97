#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <vector>

#include "actors/sim/map_geometry.h"

namespace lsnav::actors::sim {

// The map's free space for a disc of radius `clearance`: a grid whose cells are free
// when their centre is in bounds, outside every solid box and farther than `clearance`
// from every wall (and, if asked, not blocked by a caller's rule). Cells are grouped into
// 8-connected components, so callers can tell whether one point is reachable from
// another. Immutable after construction.
class ClearanceGrid {
 public:
  // Whether a cell whose centre is otherwise free is taken out all the same (an UNSAFE
  // region, a place where the lidar cannot localise); nullptr blocks nothing.
  using Blocked = std::function<bool(const Eigen::Vector2d& centre)>;

  /// metres
  ClearanceGrid(const MapGeometry& geometry, double clearance, double cell_size, const Blocked& blocked = nullptr);

  bool Free(const Eigen::Vector2d& p) const;
  // Component id of the cell holding `p`, or -1 if it is not free.
  int Component(const Eigen::Vector2d& p) const;

  // Length of the shortest 8-connected path through free cells between the cells
  // holding `from` and `to` (metres; +infinity if unconnected or not free).
  double ShortestPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;
  // The cell centres along that path, from `from`'s cell to `to`'s; empty if unconnected.
  std::vector<Eigen::Vector2d> ShortestPathCells(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;

  // Centres of free cells for which `keep` holds.
  template <typename Predicate>
  std::vector<Eigen::Vector2d> FreeCells(Predicate keep) const {
    std::vector<Eigen::Vector2d> cells;
    for (int i = 0; i < width_ * height_; ++i) {
      if (component_[i] < 0) continue;
      const Eigen::Vector2d c = Centre(i);
      if (keep(c)) cells.push_back(c);
    }
    return cells;
  }

  double cell_size() const { return cell_size_; }

  // Raw cell access for searches over the grid (GeodesicField): row-major indices.
  int width() const { return width_; }
  int height() const { return height_; }
  int Index(const Eigen::Vector2d& p) const;  // -1 outside the grid
  Eigen::Vector2d Centre(int index) const;
  bool FreeCell(int index) const { return component_[index] >= 0; }
  // The 8-connected neighbours' offsets, the 4 straight ones first, for every search over
  // the grid (its own, GeodesicField's, DetourStarts').
  static constexpr int kNeighbourDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kNeighbourDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

 private:
  // A* over free cells; fills `parent` (if given) for path recovery.
  double Search(int source, int target, std::vector<int>* parent) const;

  Eigen::Vector2d origin_;
  double cell_size_;
  int width_ = 0;
  int height_ = 0;
  std::vector<int32_t> component_;  // -1 where not free
};

}  // namespace lsnav::actors::sim
