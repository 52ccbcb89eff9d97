#include "actors/env/nav_map.h"

#include "actors/sim/map_loader.h"

namespace lsnav::actors::env {
namespace {

constexpr double kPathCell = 0.1;  // metres

}  // namespace

NavMap::NavMap(const proto::Map& map, const proto::ExperimentConfig& config)
    : geometry_(map),
      sampler_(config.env().sampler(), config.robot().radius_m(), geometry_),
      path_grid_(geometry_, config.robot().radius_m(), kPathCell) {
  if (geometry_.HasRegion(proto::UNSAFE)) {
    safe_path_grid_.emplace(geometry_, config.robot().radius_m(), kPathCell,
                            sim::ClearanceGrid::UnsafeRegions::kBlocked);
  }
}

std::shared_ptr<const NavMap> NavMap::Load(const std::string& name_or_path,
                                           const proto::ExperimentConfig& config, std::string* error) {
  proto::Map map;
  if (!sim::LoadMap(name_or_path, config.robot().radius_m(), &map, error)) return nullptr;
  auto loaded = std::make_shared<const NavMap>(map, config);
  // Every random episode would otherwise fail to start, and a rollout "succeed" at once.
  const std::string problem = loaded->sampler().Problem();
  if (!problem.empty()) {
    *error = sim::MapPath(name_or_path) + ": " + problem;
    return nullptr;
  }
  return loaded;
}

double NavMap::ShortestPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  return path_grid_.ShortestPath(from, to);
}

double NavMap::SafeShortestPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  return SafePathGrid().ShortestPath(from, to);
}

const proto::Scenario* NavMap::FindScenario(const std::string& name) const {
  for (const proto::Scenario& s : map().scenarios()) {
    if (s.name() == name) return &s;
  }
  return nullptr;
}

}  // namespace lsnav::actors::env
