#include "actors/env/nav_map.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include <fmt/format.h>
#include <google/protobuf/text_format.h>
#include <spdlog/spdlog.h>

#include "actors/env/cell_rule_cache.h"
#include "actors/sim/map_loader.h"
#include "actors/slam/scan_localisability.h"
#include "common/config/provenance.h"

namespace lsnav::actors::env {
namespace {

constexpr double kPathCell = 0.1;  // metres
// Localisability is read on a coarser lattice: three scans per point, ~0.15 ms.
constexpr double kLocalisabilityLattice = 0.2;  // metres

// The path grid's components an episode can be in: those holding a cell of a SPAWN or
// GOAL region or a scenario's start or goal; every component on a map without regions.
// The space outside a building's walls is free too, and need not be scanned.
std::set<int> UsedComponents(const sim::ClearanceGrid& grid, const sim::MapGeometry& geometry) {
  std::set<int> used;
  const bool regions = geometry.HasRegion(proto::SPAWN) || geometry.HasRegion(proto::GOAL);
  for (const Eigen::Vector2d& c : grid.FreeCells([&](const Eigen::Vector2d& c) {
         return !regions || geometry.InRegion(c, proto::SPAWN) || geometry.InRegion(c, proto::GOAL);
       })) {
    used.insert(grid.Component(c));
  }
  for (const proto::Scenario& s : geometry.map().scenarios()) {
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(s.start().x(), s.start().y()), Eigen::Vector2d(s.goal().x(), s.goal().y())}) {
      if (grid.Component(p) >= 0) used.insert(grid.Component(p));
    }
  }
  return used;
}

// The grid offsets within `radius`, (0, 0) included.
std::vector<Eigen::Vector2d> DiscOffsets(double radius, double step) {
  std::vector<Eigen::Vector2d> offsets;
  const int n = static_cast<int>(radius / step + 1e-9);
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      if (std::hypot(i, j) * step <= radius + 1e-9) offsets.emplace_back(i * step, j * step);
    }
  }
  return offsets;
}

// Whether the straight line from `a` to `b` keeps to the grid's free space. Sampled at half
// a cell: a wall's band of clearance is at least two cells wide, so none is stepped over.
bool InSight(const sim::ClearanceGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const int samples = static_cast<int>(std::ceil((b - a).norm() / (grid.cell_size() / 2)));
  for (int k = 1; k <= samples; ++k) {
    if (!grid.Free(a + (b - a) * (static_cast<double>(k) / samples))) return false;
  }
  return true;
}

// Everything the localisable rule of a cell reads: the map, the robot's size (which
// components an episode uses), the lidar and scan model, the threshold and its margin.
std::string LocalisableRuleKey(const proto::Map& map, const proto::ExperimentConfig& config) {
  std::string map_text, lidar, localisation;
  google::protobuf::TextFormat::PrintToString(map, &map_text);
  google::protobuf::TextFormat::PrintToString(config.lidar(), &lidar);
  google::protobuf::TextFormat::PrintToString(config.localisation(), &localisation);
  return fmt::format("map {} cell {} lattice {} radius {} max_std {} margin {} lidar {} localisation {}",
                     common::TextHash(map_text), kPathCell,
                     kLocalisabilityLattice, config.robot().radius_m(), config.env().reward().localisable_max_std_m(),
                     config.env().reward().localisable_margin_m(), common::TextHash(lidar),
                     common::TextHash(localisation));
}

}  // namespace

NavMap::NavMap(const proto::Map& map, const proto::ExperimentConfig& config)
    : geometry_(map),
      sampler_(config.env().sampler(), config.robot().radius_m(), geometry_),
      path_grid_(geometry_, config.robot().radius_m(), kPathCell) {
  if (geometry_.HasRegion(proto::UNSAFE)) {
    safe_path_grid_.emplace(geometry_, config.robot().radius_m(), kPathCell,
                            [this](const Eigen::Vector2d& c) { return geometry_.InRegion(c, proto::UNSAFE); });
  }
  if (config.env().reward().shaping() != proto::ESTIMATED_STRAIGHT_LINE) shaping_grid_.emplace(ShapingGrid(config));
  if (shaping_grid_ && config.actor().detour_start_fraction() > 0) {
    unblocked_grid_.emplace(geometry_, config.robot().radius_m() + config.env().reward().shaping_clearance_m(), kPathCell);
    const proto::ActorOptions& actor = config.actor();
    detour_starts_.emplace(sampler_, *unblocked_grid_, *shaping_grid_, actor.detour_start_radius_m(),
                           actor.has_detour_min_extra_m() ? actor.detour_min_extra_m() : sim::DetourStarts::kCorridorExtraM,
                           actor.has_detour_max_extra_m() ? actor.detour_max_extra_m() : sim::DetourStarts::kNoMaxExtra);
  }
}

sim::ClearanceGrid NavMap::ShapingGrid(const proto::ExperimentConfig& config) const {
  const proto::RewardOptions& reward = config.env().reward();
  const double clearance = config.robot().radius_m() + reward.shaping_clearance_m();
  if (reward.shaping() == proto::TRUE_SAFE_GEODESIC) {
    return {geometry_, clearance, kPathCell, [this](const Eigen::Vector2d& c) { return geometry_.InRegion(c, proto::UNSAFE); }};
  }
  if (reward.shaping() != proto::TRUE_LOCALISABLE_GEODESIC) return {geometry_, clearance, kPathCell};
  // Built only if a cell is missing from the cache: its lidar and lattice are the cost.
  std::optional<slam::ScanLocalisability> localisability;
  std::optional<std::set<int>> used;
  const auto weak = [&](const Eigen::Vector2d& p) {
    if (!localisability) localisability.emplace(geometry_, config.lidar(), config.localisation(), kLocalisabilityLattice);
    return used->count(path_grid_.Component(p)) > 0 && localisability->WorstStd(p) > reward.localisable_max_std_m();
  };
  // In sight only: a weak place beyond a wall (a thin segment) is another room's.
  const std::vector<Eigen::Vector2d> margin = DiscOffsets(reward.localisable_margin_m(), kPathCell);
  const auto blocked = [&](const Eigen::Vector2d& c) {
    if (!used) used = UsedComponents(path_grid_, geometry_);
    if (used->count(path_grid_.Component(c)) == 0) return true;
    return std::any_of(margin.begin(), margin.end(),
                       [&](const Eigen::Vector2d& o) { return weak(c + o) && InSight(path_grid_, c, c + o); });
  };
  const std::string key = LocalisableRuleKey(geometry_.map(), config);
  const std::string directory = CacheDirectory();
  CellRuleCache cache(directory.empty() ? "" : directory + "/localisable-" + common::TextHash(key) + ".cells", key,
                      path_grid_.width() * path_grid_.height());
  sim::ClearanceGrid grid(geometry_, clearance, kPathCell, [&](const Eigen::Vector2d& c) {
    return cache.Get(path_grid_.Index(c), [&] { return blocked(c); });
  });
  // A cache that cannot be written costs the next start time, not this one its field.
  std::error_code ignored;
  if (!directory.empty()) std::filesystem::create_directories(directory, ignored);
  if (std::string error; !cache.Save(&error)) spdlog::warn("localisable field not cached: {}", error);
  return grid;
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

std::vector<std::shared_ptr<const NavMap>> NavMap::LoadTraining(const proto::ExperimentConfig& config,
                                                                 std::string* error) {
  const auto& names = config.simulator().training_maps();
  if (names.empty()) {
    auto map = Load(config.simulator().map(), config, error);
    if (map == nullptr) return {};
    return {map};
  }
  std::vector<std::shared_ptr<const NavMap>> maps;
  std::map<std::string, std::shared_ptr<const NavMap>> loaded;  // a map listed twice is drawn twice as often
  for (int i = 0; i < names.size(); ++i) {
    auto& map = loaded[names[i]];
    if (map == nullptr) map = Load(names[i], config, error);
    if (map == nullptr) {
      *error = "simulator.training_maps[" + std::to_string(i) + "]: " + *error;
      return {};
    }
    maps.push_back(map);
  }
  return maps;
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
