#include "actors/sim/ray_caster.h"

#include <cmath>
#include <limits>

namespace lsnav::actors::sim {
namespace {

double Cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

// Wraps to [0, 2pi).
double Positive(double angle) {
  angle = std::fmod(angle, 2 * M_PI);
  return angle < 0 ? angle + 2 * M_PI : angle;
}

}  // namespace

RayCaster::RayCaster(const MapGeometry& geometry, int num_rays)
    : segments_(geometry.segments()), num_rays_(num_rays), step_(2 * M_PI / num_rays) {
  unit_.reserve(num_rays);
  for (int k = 0; k < num_rays; ++k) unit_.emplace_back(std::cos(k * step_), std::sin(k * step_));
}

void RayCaster::Cast(const common::Pose2& pose, double max_range, float* ranges,
                     int* segment_ids) const {
  constexpr float kNoHit = std::numeric_limits<float>::infinity();
  for (int k = 0; k < num_rays_; ++k) ranges[k] = kNoHit;
  if (segment_ids != nullptr) std::fill(segment_ids, segment_ids + num_rays_, -1);

  const Eigen::Vector2d origin = pose.position();
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (size_t i = 0; i < segments_.size(); ++i) {
    const Eigen::Vector2d pa = segments_[i].a - origin;
    const Eigen::Vector2d pb = segments_[i].b - origin;
    if (PointSegmentDistance(Eigen::Vector2d::Zero(), pa, pb) > max_range) continue;
    const Eigen::Vector2d edge = pb - pa;

    // The segment subtends less than pi (it never passes through the origin), so the
    // shorter arc between its ends' bearings holds every ray that can hit it.
    double from = Positive(std::atan2(pa.y(), pa.x()) - pose.theta);
    double to = Positive(std::atan2(pb.y(), pb.x()) - pose.theta);
    double span = Positive(to - from);
    if (span > M_PI) {
      std::swap(from, to);
      span = 2 * M_PI - span;
    }
    // One ray of margin either side; the exact test below rejects misses.
    const int first = static_cast<int>(std::floor(from / step_)) - 1;
    const int last = static_cast<int>(std::ceil((from + span) / step_)) + 1;
    for (int j = first; j <= last; ++j) {
      const int k = ((j % num_rays_) + num_rays_) % num_rays_;
      const Eigen::Vector2d d(c * unit_[k].x() - s * unit_[k].y(), s * unit_[k].x() + c * unit_[k].y());
      const double denominator = Cross(d, edge);
      if (std::abs(denominator) < 1e-12) continue;  // ray parallel to the segment
      const double t = Cross(pa, edge) / denominator;
      const double along = Cross(pa, d) / denominator;
      if (t <= 0 || along < 0 || along > 1 || t > max_range || t >= ranges[k]) continue;
      ranges[k] = static_cast<float>(t);
      if (segment_ids != nullptr) segment_ids[k] = static_cast<int>(i);
    }
  }
}

}  // namespace lsnav::actors::sim
