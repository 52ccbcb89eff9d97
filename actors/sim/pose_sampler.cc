#include "actors/sim/pose_sampler.h"

namespace lsnav::actors::sim {
namespace {

constexpr int kMaxDraws = 1000;

}  // namespace

PoseSampler::PoseSampler(const proto::SamplerOptions& options, double robot_radius_m,
                         const MapGeometry& geometry)
    : options_(options),
      geometry_(geometry),
      clearance_(robot_radius_m + options.clearance_margin_m()),
      grid_(geometry, clearance_, kCellSize) {
  const bool has_spawn = geometry.HasRegion(proto::SPAWN);
  const bool has_goal = geometry.HasRegion(proto::GOAL);
  start_cells_ = grid_.FreeCells([&](const Eigen::Vector2d& c) {
    return !has_spawn || geometry.InRegion(c, proto::SPAWN);
  });
  goal_cells_ = grid_.FreeCells([&](const Eigen::Vector2d& c) {
    return !has_goal || geometry.InRegion(c, proto::GOAL);
  });
}

Eigen::Vector2d PoseSampler::Draw(const std::vector<Eigen::Vector2d>& cells,
                                  std::mt19937_64* rng) const {
  std::uniform_int_distribution<size_t> pick(0, cells.size() - 1);
  std::uniform_real_distribution<double> jitter(-0.5 * kCellSize, 0.5 * kCellSize);
  const Eigen::Vector2d c = cells[pick(*rng)];
  return c + Eigen::Vector2d(jitter(*rng), jitter(*rng));
}

bool PoseSampler::Clear(const Eigen::Vector2d& p) const {
  return geometry_.DistanceToNearestWall(p) > clearance_ && !geometry_.InsideSolid(p);
}

bool PoseSampler::Sample(std::mt19937_64* rng, common::Pose2* start, Eigen::Vector2d* goal) const {
  if (start_cells_.empty() || goal_cells_.empty()) return false;
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    const Eigen::Vector2d s = Draw(start_cells_, rng);
    const Eigen::Vector2d g = Draw(goal_cells_, rng);
    // The jitter may leave the free cell, so re-check the exact clearance.
    if (!Clear(s) || !Clear(g)) continue;
    if ((s - g).norm() < options_.min_start_goal_distance_m()) continue;
    if (grid_.Component(s) < 0 || grid_.Component(s) != grid_.Component(g)) continue;
    *start = {s.x(), s.y(), heading(*rng)};
    *goal = g;
    return true;
  }
  return false;
}

std::string PoseSampler::Problem() const {
  const double clearance = clearance_;
  auto where = [&](proto::RegionKind kind, const char* name) {
    return geometry_.HasRegion(kind) ? std::string("in its ") + name + " regions" : std::string("anywhere in bounds");
  };
  if (start_cells_.empty()) {
    return "no free space for a start " + where(proto::SPAWN, "SPAWN") + " (" + std::to_string(clearance) +
           " m from every wall, outside solid boxes)";
  }
  if (goal_cells_.empty()) {
    return "no free space for a goal " + where(proto::GOAL, "GOAL") + " (" + std::to_string(clearance) +
           " m from every wall, outside solid boxes)";
  }
  std::mt19937_64 rng(1);
  common::Pose2 start;
  Eigen::Vector2d goal;
  if (!Sample(&rng, &start, &goal)) {
    return "no start and goal " + std::to_string(options_.min_start_goal_distance_m()) +
           " m apart in one connected free area";
  }
  return "";
}

}  // namespace lsnav::actors::sim
