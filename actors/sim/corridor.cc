#include "actors/sim/corridor.h"

#include <cmath>

namespace lsnav::actors::sim {
namespace {

constexpr double kOnEdge = 1e-3;  // metres

}  // namespace

Corridor::Corridor(const MapGeometry& geometry, const proto::Region& region,
                   const Eigen::Vector2d& room_point)
    : region_(region), side_wall_(geometry.segments().size(), false) {
  const auto& r = region.rectangle();
  const bool along_x = r.max().x() - r.min().x() >= r.max().y() - r.min().y();
  for (size_t i = 0; i < geometry.segments().size(); ++i) {
    const WallSegment& s = geometry.segments()[i];
    // On one of the long edges, and overlapping the region along the axis.
    if (along_x) {
      const bool on_edge = (std::abs(s.a.y() - r.min().y()) < kOnEdge && std::abs(s.b.y() - r.min().y()) < kOnEdge) ||
                           (std::abs(s.a.y() - r.max().y()) < kOnEdge && std::abs(s.b.y() - r.max().y()) < kOnEdge);
      side_wall_[i] = on_edge && std::max(s.a.x(), s.b.x()) > r.min().x() && std::min(s.a.x(), s.b.x()) < r.max().x();
    } else {
      const bool on_edge = (std::abs(s.a.x() - r.min().x()) < kOnEdge && std::abs(s.b.x() - r.min().x()) < kOnEdge) ||
                           (std::abs(s.a.x() - r.max().x()) < kOnEdge && std::abs(s.b.x() - r.max().x()) < kOnEdge);
      side_wall_[i] = on_edge && std::max(s.a.y(), s.b.y()) > r.min().y() && std::min(s.a.y(), s.b.y()) < r.max().y();
    }
  }
  // The two short edges; the mouth is the one nearer the room.
  Eigen::Vector2d a1, b1, a2, b2;
  if (along_x) {
    a1 = {r.min().x(), r.min().y()}, b1 = {r.min().x(), r.max().y()};
    a2 = {r.max().x(), r.min().y()}, b2 = {r.max().x(), r.max().y()};
  } else {
    a1 = {r.min().x(), r.min().y()}, b1 = {r.max().x(), r.min().y()};
    a2 = {r.min().x(), r.max().y()}, b2 = {r.max().x(), r.max().y()};
  }
  const bool first = PointSegmentDistance(room_point, a1, b1) <= PointSegmentDistance(room_point, a2, b2);
  mouth_a_ = first ? a1 : a2;
  mouth_b_ = first ? b1 : b2;
}

double Corridor::MouthDistance(const Eigen::Vector2d& p) const {
  return PointSegmentDistance(p, mouth_a_, mouth_b_);
}

bool Corridor::Featureless(const std::vector<int>& segment_ids) const {
  bool any = false;
  for (int id : segment_ids) {
    if (id < 0) continue;
    if (!side_wall_[id]) return false;
    any = true;
  }
  return any;
}

const proto::Region* FindUnsafeRegion(const proto::Map& map, const Eigen::Vector2d& p) {
  const proto::Region* first = nullptr;
  for (const proto::Region& r : map.regions()) {
    if (r.kind() != proto::UNSAFE) continue;
    if (InRectangle(p, r.rectangle())) return &r;
    if (first == nullptr) first = &r;
  }
  return first;
}

}  // namespace lsnav::actors::sim
