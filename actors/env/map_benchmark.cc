#include "actors/env/map_benchmark.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "actors/env/nav_map.h"
#include "actors/sim/clearance_grid.h"
#include "common/math/statistics.h"

namespace lsnav::actors::env {
namespace {

using Clock = std::chrono::steady_clock;

double MillisSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The free-cell rule ClearanceGrid documents, cell by cell: what it computed before it
// visited only the cells near each wall. Returns the cells where the two differ.
int CellsDifferingFromTheRule(const sim::MapGeometry& geometry, const sim::ClearanceGrid& grid, double clearance) {
  int differing = 0;
  for (int i = 0; i < grid.width() * grid.height(); ++i) {
    const Eigen::Vector2d c = grid.Centre(i);
    const bool free =
        geometry.InBounds(c) && !geometry.InsideSolid(c) && geometry.DistanceToNearestWall(c) > clearance;
    differing += free != grid.FreeCell(i);
  }
  return differing;
}

}  // namespace

bool RunMapBenchmark(const proto::ExperimentConfig& config, int loads, proto::MapBenchmark* result,
                     std::string* error) {
  std::shared_ptr<const NavMap> map;
  const double clearance = config.robot().radius_m() + config.env().sampler().clearance_margin_m();
  const double cell = sim::PoseSampler::kCellSize;
  std::vector<double> load_ms, cached_load_ms, grid_ms, rule_ms, ratios;
  int differing = 0, cells = 0;
  // A cache directory of this run alone, emptied before every first load.
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("lsnav_bench_map_" + std::to_string(::getpid()));
  const char* user_directory = std::getenv("LSNAV_CACHE_DIR");
  const std::string restore = user_directory != nullptr ? user_directory : "";
  ::setenv("LSNAV_CACHE_DIR", directory.c_str(), 1);
  for (int i = 0; i < loads; ++i) {
    std::filesystem::remove_all(directory);
    for (std::vector<double>* times : {&load_ms, &cached_load_ms}) {
      const auto start = Clock::now();
      map = NavMap::Load(config.simulator().map(), config, error);
      if (map == nullptr) break;
      times->push_back(MillisSince(start));
    }
    if (map == nullptr) break;

    auto start = Clock::now();
    const sim::ClearanceGrid grid(map->geometry(), clearance, cell);
    grid_ms.push_back(MillisSince(start));
    start = Clock::now();
    differing = std::max(differing, CellsDifferingFromTheRule(map->geometry(), grid, clearance));
    rule_ms.push_back(MillisSince(start));
    ratios.push_back(rule_ms.back() / grid_ms.back());
    cells = grid.width() * grid.height();
  }
  std::filesystem::remove_all(directory);
  if (user_directory != nullptr) {
    ::setenv("LSNAV_CACHE_DIR", restore.c_str(), 1);
  } else {
    ::unsetenv("LSNAV_CACHE_DIR");
  }
  if (map == nullptr) return false;
  result->set_map(map->map().name());
  result->set_loads(loads);
  result->set_num_walls(static_cast<int>(map->geometry().segments().size()));
  result->set_grid_cells(cells);
  result->set_load_ms(common::Median(load_ms));
  result->set_cached_load_ms(common::Median(cached_load_ms));
  result->set_sampler_grid_ms(common::Median(grid_ms));
  result->set_per_cell_rule_ms(common::Median(rule_ms));
  result->set_per_cell_rule_over_grid(common::Median(ratios));
  result->set_cells_differing(differing);
  return true;
}

}  // namespace lsnav::actors::env
