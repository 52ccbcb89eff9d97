#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "actors/sim/clearance_grid.h"
#include "actors/sim/detour_starts.h"
#include "actors/sim/geodesic_field.h"
#include "actors/sim/map_geometry.h"
#include "actors/sim/pose_sampler.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::env {

// A loaded map with what every environment on it shares: geometry, the start/goal
// sampler and the grids that give shortest paths, for SPL and around UNSAFE regions.
// Immutable, so one instance serves any number of environments and threads.
class NavMap {
 public:
  // Loads and validates `name_or_path`; nullptr and `error` on failure.
  static std::shared_ptr<const NavMap> Load(const std::string& name_or_path,
                                            const proto::ExperimentConfig& config, std::string* error);
  // The maps an actor trains on: simulator.training_maps, or simulator.map alone. Empty
  // and `error` naming the entry if one fails to load.
  static std::vector<std::shared_ptr<const NavMap>> LoadTraining(const proto::ExperimentConfig& config,
                                                                 std::string* error);

  const proto::Map& map() const { return geometry_.map(); }
  const sim::MapGeometry& geometry() const { return geometry_; }
  const sim::PoseSampler& sampler() const { return sampler_; }
  // Shortest path for a robot-sized disc: 8-connected on a 0.1 m grid, so within ~8% of
  // the any-angle length.
  double ShortestPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;
  // The same, for a path that never enters an UNSAFE region (+infinity if there is none):
  // what an agent that keeps its localisation must at least drive.
  double SafeShortestPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;
  // The field the configured geodesic shaping pays progress along (env.reward.shaping):
  // the shortest path to `goal` from anywhere, kept out of UNSAFE regions or poorly
  // localisable places as the shaping says and env.reward.shaping_clearance_m farther
  // from walls than the robot's radius; +infinity where that is blocked. Unusable with
  // ESTIMATED_STRAIGHT_LINE.
  sim::GeodesicField ShapingFieldTo(const Eigen::Vector2d& goal) const {
    return shaping_grid_ ? sim::GeodesicField(*shaping_grid_, goal) : sim::GeodesicField();
  }
  // A scenario by name, or nullptr.
  const proto::Scenario* FindScenario(const std::string& name) const;
  // The detour curriculum's starts (actor.detour_start_fraction), or nullptr when it is
  // off or the shaping is the straight line.
  const sim::DetourStarts* detour_starts() const { return detour_starts_ ? &*detour_starts_ : nullptr; }

  NavMap(const proto::Map& map, const proto::ExperimentConfig& config);

 private:
  sim::MapGeometry geometry_;
  sim::PoseSampler sampler_;
  sim::ClearanceGrid path_grid_;
  // Only for a map with UNSAFE regions; without any, the safe path is the shortest one,
  // and neither the grid nor a second search per episode is needed.
  std::optional<sim::ClearanceGrid> safe_path_grid_;
  // Only with a geodesic shaping. For TRUE_LOCALISABLE_GEODESIC a scan's localisability
  // is evaluated at every cell.
  std::optional<sim::ClearanceGrid> shaping_grid_;
  // Only with the detour curriculum: the shaping grid's free space with nothing blocked,
  // which tells the places the shaping keeps out of.
  std::optional<sim::ClearanceGrid> unblocked_grid_;
  std::optional<sim::DetourStarts> detour_starts_;
  sim::ClearanceGrid ShapingGrid(const proto::ExperimentConfig& config) const;
  const sim::ClearanceGrid& SafePathGrid() const { return safe_path_grid_ ? *safe_path_grid_ : path_grid_; }
};

}  // namespace lsnav::actors::env
