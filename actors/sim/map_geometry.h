#pragma once

#include <Eigen/Core>

#include <vector>

#include "lsnav/proto/map.pb.h"

namespace lsnav::actors::sim {

// One straight piece of wall, in metres.
struct WallSegment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
  int wall_index;  // index into Map.walls, for error messages and analysis
};

// A map flattened into segments and boxes, with the geometric queries the simulator,
// sampler and analysis need. Immutable after construction, so safe to share across threads.
class MapGeometry {
 public:
  explicit MapGeometry(const proto::Map& map);

  const proto::Map& map() const { return map_; }
  const std::vector<WallSegment>& segments() const { return segments_; }

  /// metres from `p` to the closest wall segment
  double DistanceToNearestWall(const Eigen::Vector2d& p) const;
  // Inside a solid box (a rectangle wall), where the robot can never be.
  bool InsideSolid(const Eigen::Vector2d& p) const;
  bool InBounds(const Eigen::Vector2d& p) const;
  // Inside any region of this kind.
  bool InRegion(const Eigen::Vector2d& p, proto::RegionKind kind) const;
  bool HasRegion(proto::RegionKind kind) const;

 private:
  proto::Map map_;
  std::vector<WallSegment> segments_;
  std::vector<proto::Rectangle> solids_;
};

// Distance from `p` to the segment a-b.
double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b);

bool InRectangle(const Eigen::Vector2d& p, const proto::Rectangle& r);

}  // namespace lsnav::actors::sim
