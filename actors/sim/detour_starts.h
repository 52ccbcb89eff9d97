#pragma once

#include <Eigen/Core>

#include <limits>
#include <random>
#include <vector>

#include "actors/sim/clearance_grid.h"
#include "actors/sim/pose_sampler.h"
#include "common/math/pose2.h"

namespace lsnav::actors::sim {

// Starts and goals for the detour curriculum (actor.detour_start_fraction): the start is
// within `radius_m` (through free space) of a place the shaping's path keeps out of, the
// goal's shortest path enters that place within `radius_m` of the start, going round it
// is at least `min_extra_m` and at most `max_extra_m` longer, and the robot faces along
// the shortest path. With the defaults that is the paper's Fig. 2 local minimum: the goal
// straight ahead behind a corridor where the lidar cannot localise; with [0, 1] it is a
// weak spot by a wall that a wider line avoids. The places are the cells `open` keeps
// free and `shaping` blocks, so the curriculum follows whatever the shaping avoids, on
// any map, labelled or not.
// Starts and goals also obey the sampler's regions, clearance and minimum distance.
// Immutable; the grids and the sampler must outlive it.
class DetourStarts {
 public:
  // `open` and `shaping` must share one layout (geometry, clearance, cell size) and differ
  // only in what `shaping` blocks.
  DetourStarts(const PoseSampler& sampler, const ClearanceGrid& open, const ClearanceGrid& shaping, double radius_m,
               double min_extra_m = kCorridorExtraM, double max_extra_m = kNoMaxExtra);

  // metres: more than a step aside from a wall's weak spot (actor.detour_min_extra_m's default).
  static constexpr double kCorridorExtraM = 2.0;
  // No bound on how much longer the way round may be (actor.detour_max_extra_m unset).
  static constexpr double kNoMaxExtra = std::numeric_limits<double>::infinity();

  // False if the map has no such start, or no goal beyond one was found in a bounded
  // number of draws; the caller then draws an ordinary episode.
  bool Sample(std::mt19937_64* rng, common::Pose2* start, Eigen::Vector2d* goal) const;

  bool empty() const { return starts_.empty(); }

 private:
  bool Blocked(int index) const { return open_.FreeCell(index) && !shaping_.FreeCell(index); }
  // Metres through `open`'s free cells from each cell to the nearest blocked one (+infinity
  // beyond radius_m_).
  std::vector<double> DistanceToBlocked() const;
  // Metres along a path of cell centres to its first blocked cell; +infinity if none is.
  double DistanceToFirstBlocked(const std::vector<Eigen::Vector2d>& path) const;

  const PoseSampler& sampler_;
  const ClearanceGrid& open_;
  const ClearanceGrid& shaping_;
  const double radius_m_;
  const double min_extra_m_, max_extra_m_;
  std::vector<Eigen::Vector2d> starts_;  // sampler start cells near a blocked place
};

}  // namespace lsnav::actors::sim
