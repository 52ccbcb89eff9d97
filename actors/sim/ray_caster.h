#pragma once

#include <vector>

#include "actors/sim/map_geometry.h"
#include "common/math/pose2.h"

namespace lsnav::actors::sim {

// Casts a fan of evenly spaced rays from one origin against a map's wall segments.
//
// Rays share their origin, so instead of testing every ray against every segment it
// sweeps each segment within range over the angular interval it subtends and only
// intersects the rays inside it: exact, and several times faster than b2World::RayCast
// (see `lsnav bench sim`). Thread-compatible: Cast() is const.
class RayCaster {
 public:
  RayCaster(const MapGeometry& geometry, int num_rays);

  int num_rays() const { return num_rays_; }

  // ranges[k] = metres to the closest wall along the ray at pose.theta + k * 2pi / num_rays,
  // or +infinity if nothing is within max_range. If `segment_ids` is given, it gets the
  // hit segment's index into MapGeometry::segments() (or -1).
  void Cast(const common::Pose2& pose, double max_range, float* ranges,
            int* segment_ids = nullptr) const;

 private:
  std::vector<WallSegment> segments_;
  int num_rays_;
  double step_;                       // rad between rays
  std::vector<Eigen::Vector2d> unit_;  // ray directions at heading 0
};

}  // namespace lsnav::actors::sim
