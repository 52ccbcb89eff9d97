#include "actors/sim/detour_starts.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace lsnav::actors::sim {
namespace {

constexpr int kMaxDraws = 200;
// The heading aims at the path this far ahead, past the turns of the first cells.
constexpr double kAimAheadM = 1.0;
// radians either side of that aim: the corridor scenarios face the corridor exactly,
// the curriculum a little around it.
constexpr double kHeadingJitterRad = 0.3;

constexpr const int* kDx = ClearanceGrid::kNeighbourDx;
constexpr const int* kDy = ClearanceGrid::kNeighbourDy;

}  // namespace

DetourStarts::DetourStarts(const PoseSampler& sampler, const ClearanceGrid& open, const ClearanceGrid& shaping,
                           double radius_m, double min_extra_m, double max_extra_m)
    : sampler_(sampler),
      open_(open),
      shaping_(shaping),
      radius_m_(radius_m),
      min_extra_m_(min_extra_m),
      max_extra_m_(max_extra_m) {
  const std::vector<double> distance = DistanceToBlocked();
  for (const Eigen::Vector2d& c : sampler.start_cells()) {
    const int i = open.Index(c);
    // A start inside a blocked place has no shaping value (the episode would fall back
    // to the straight line), so it is not a detour start.
    if (i >= 0 && shaping.FreeCell(i) && distance[i] <= radius_m_) starts_.push_back(c);
  }
}

std::vector<double> DetourStarts::DistanceToBlocked() const {
  const int cells = open_.width() * open_.height();
  std::vector<double> distance(cells, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (int i = 0; i < cells; ++i) {
    if (Blocked(i)) {
      distance[i] = 0;
      open.push({0.0, i});
    }
  }
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > distance[i]) continue;
    for (int n = 0; n < 8; ++n) {
      const int x = i % open_.width() + kDx[n], y = i / open_.width() + kDy[n];
      if (x < 0 || y < 0 || x >= open_.width() || y >= open_.height()) continue;
      const int j = y * open_.width() + x;
      const double next = d + open_.cell_size() * (n < 4 ? 1.0 : M_SQRT2);
      if (!open_.FreeCell(j) || next >= distance[j] || next > radius_m_) continue;
      distance[j] = next;
      open.push({next, j});
    }
  }
  return distance;
}

double DetourStarts::DistanceToFirstBlocked(const std::vector<Eigen::Vector2d>& path) const {
  double along = 0;
  for (size_t k = 0; k < path.size(); ++k) {
    if (k > 0) along += (path[k] - path[k - 1]).norm();
    if (Blocked(open_.Index(path[k]))) return along;
  }
  return std::numeric_limits<double>::infinity();
}

bool DetourStarts::Sample(std::mt19937_64* rng, common::Pose2* start, Eigen::Vector2d* goal) const {
  if (starts_.empty() || sampler_.goal_cells().empty()) return false;
  std::uniform_real_distribution<double> jitter(-kHeadingJitterRad, kHeadingJitterRad);
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    const Eigen::Vector2d s = sampler_.Draw(starts_, rng);
    const Eigen::Vector2d g = sampler_.Draw(sampler_.goal_cells(), rng);
    if (!sampler_.Clear(s) || !sampler_.Clear(g)) continue;
    if ((s - g).norm() < sampler_.options().min_start_goal_distance_m()) continue;
    // A goal the shaping cannot reach would leave the episode on the straight line.
    if (shaping_.Component(s) < 0 || shaping_.Component(s) != shaping_.Component(g)) continue;
    // The place is the one at hand, within the radius along the way, and going round it
    // adds what the curriculum asks for.
    const std::vector<Eigen::Vector2d> path = open_.ShortestPathCells(s, g);
    if (DistanceToFirstBlocked(path) > radius_m_) continue;
    double shortest = 0;
    for (size_t k = 1; k < path.size(); ++k) shortest += (path[k] - path[k - 1]).norm();
    const double extra = shaping_.ShortestPath(s, g) - shortest;
    if (extra < min_extra_m_ || extra > max_extra_m_) continue;
    Eigen::Vector2d aim = path.back();
    for (const Eigen::Vector2d& c : path) {
      if ((c - s).norm() >= kAimAheadM) {
        aim = c;
        break;
      }
    }
    *start = {s.x(), s.y(), std::remainder(std::atan2(aim.y() - s.y(), aim.x() - s.x()) + jitter(*rng), 2 * M_PI)};
    *goal = g;
    return true;
  }
  return false;
}

}  // namespace lsnav::actors::sim
