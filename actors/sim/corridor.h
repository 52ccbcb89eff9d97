#pragma once

#include <Eigen/Core>

#include <vector>

#include "actors/sim/map_geometry.h"

namespace lsnav::actors::sim {

// A corridor as the analysis tools see it: an UNSAFE region, the wall segments that run
// along its two long sides, and its mouth (the short side nearest a given room point).
class Corridor {
 public:
  Corridor(const MapGeometry& geometry, const proto::Region& region, const Eigen::Vector2d& room_point);

  bool Contains(const Eigen::Vector2d& p) const { return InRectangle(p, region_.rectangle()); }
  /// metres from `p` to the mouth's segment
  double MouthDistance(const Eigen::Vector2d& p) const;
  // Whether a noise-free scan, given as the hit segment of each beam (-1: no return),
  // sees nothing but the two side walls: nothing constrains a pose along the axis.
  bool Featureless(const std::vector<int>& segment_ids) const;
  bool IsSideWall(int segment) const { return side_wall_[segment]; }

 private:
  proto::Region region_;
  Eigen::Vector2d mouth_a_, mouth_b_;
  std::vector<bool> side_wall_;
};

// The map's UNSAFE region that contains `p`, or the first one if none does; nullptr if
// the map has none.
const proto::Region* FindUnsafeRegion(const proto::Map& map, const Eigen::Vector2d& p);

}  // namespace lsnav::actors::sim
