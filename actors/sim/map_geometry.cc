#include "actors/sim/map_geometry.h"

#include <algorithm>
#include <limits>

namespace lsnav::actors::sim {
namespace {

Eigen::Vector2d ToVector(const proto::Point& p) { return {p.x(), p.y()}; }

}  // namespace

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

bool InRectangle(const Eigen::Vector2d& p, const proto::Rectangle& r) {
  return p.x() >= r.min().x() && p.x() <= r.max().x() && p.y() >= r.min().y() &&
         p.y() <= r.max().y();
}

MapGeometry::MapGeometry(const proto::Map& map) : map_(map) {
  for (int i = 0; i < map.walls_size(); ++i) {
    const proto::Wall& wall = map.walls(i);
    auto add = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      segments_.push_back({a, b, i});
    };
    switch (wall.shape_case()) {
      case proto::Wall::kSegment:
        add(ToVector(wall.segment().a()), ToVector(wall.segment().b()));
        break;
      case proto::Wall::kPolyline: {
        const auto& points = wall.polyline().points();
        for (int k = 0; k + 1 < points.size(); ++k) add(ToVector(points[k]), ToVector(points[k + 1]));
        if (wall.polyline().closed() && points.size() > 2) {
          add(ToVector(points[points.size() - 1]), ToVector(points[0]));
        }
        break;
      }
      case proto::Wall::kRectangle: {
        const Eigen::Vector2d lo = ToVector(wall.rectangle().min());
        const Eigen::Vector2d hi = ToVector(wall.rectangle().max());
        const Eigen::Vector2d lo_hi(lo.x(), hi.y()), hi_lo(hi.x(), lo.y());
        add(lo, hi_lo);
        add(hi_lo, hi);
        add(hi, lo_hi);
        add(lo_hi, lo);
        solids_.push_back(wall.rectangle());
        break;
      }
      case proto::Wall::SHAPE_NOT_SET:
        break;
    }
  }
}

double MapGeometry::DistanceToNearestWall(const Eigen::Vector2d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const WallSegment& s : segments_) best = std::min(best, PointSegmentDistance(p, s.a, s.b));
  return best;
}

bool MapGeometry::InsideSolid(const Eigen::Vector2d& p) const {
  return std::any_of(solids_.begin(), solids_.end(),
                     [&](const proto::Rectangle& r) { return InRectangle(p, r); });
}

bool MapGeometry::InBounds(const Eigen::Vector2d& p) const { return InRectangle(p, map_.bounds()); }

bool MapGeometry::InRegion(const Eigen::Vector2d& p, proto::RegionKind kind) const {
  return std::any_of(map_.regions().begin(), map_.regions().end(), [&](const proto::Region& r) {
    return r.kind() == kind && InRectangle(p, r.rectangle());
  });
}

bool MapGeometry::HasRegion(proto::RegionKind kind) const {
  return std::any_of(map_.regions().begin(), map_.regions().end(),
                     [&](const proto::Region& r) { return r.kind() == kind; });
}

}  // namespace lsnav::actors::sim
