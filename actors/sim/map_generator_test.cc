#include "actors/sim/map_generator.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "actors/sim/clearance_grid.h"
#include "actors/sim/map_geometry.h"
#include "actors/sim/map_loader.h"
#include "actors/sim/pose_sampler.h"

namespace lsnav::actors::sim {
namespace {

constexpr double kRadius = 0.105;
constexpr double kCell = 0.1;
constexpr int kSeeds = 40;

proto::Map Load(const std::string& name) {
  proto::Map map;
  std::string error;
  EXPECT_TRUE(LoadMap(name, kRadius, &map, &error)) << error;
  return map;
}

// Every generated map is valid, and each of its scenarios is Fig. 2's local minimum: the
// shortest way runs through the UNSAFE corridor, and a way round it exists and is longer.
TEST(MapGenerator, EverySeedGivesAValidMapWhoseScenariosHaveALongerWayRoundTheCorridor) {
  for (int seed = 0; seed < kSeeds; ++seed) {
    const proto::Map map = Load(std::string(MapGenerator::kPrefix) + std::to_string(seed));
    ASSERT_EQ(map.scenarios_size(), 4) << seed;
    const MapGeometry geometry(map);
    const ClearanceGrid open(geometry, kRadius, kCell);
    const ClearanceGrid safe(geometry, kRadius, kCell,
                             [&](const Eigen::Vector2d& c) { return geometry.InRegion(c, proto::UNSAFE); });
    for (const auto& s : map.scenarios()) {
      const Eigen::Vector2d start(s.start().x(), s.start().y()), goal(s.goal().x(), s.goal().y());
      const auto path = open.ShortestPathCells(start, goal);
      ASSERT_FALSE(path.empty()) << seed << " " << s.name();
      int inside = 0;
      for (const auto& c : path) inside += geometry.InRegion(c, proto::UNSAFE);
      EXPECT_GT(inside * kCell, 5.0) << seed << " " << s.name() << ": the shortest way skirts the corridor";
      EXPECT_GT(safe.ShortestPath(start, goal), open.ShortestPath(start, goal) + 2) << seed << " " << s.name();
    }
  }
}

// Boxes never cut a room off: every start cell reaches every goal cell.
TEST(MapGenerator, EveryStartReachesEveryGoal) {
  proto::SamplerOptions options;
  options.set_clearance_margin_m(0.1);
  options.set_min_start_goal_distance_m(1.0);
  for (int seed = 0; seed < kSeeds; ++seed) {
    const proto::Map map = Load(std::string(MapGenerator::kPrefix) + std::to_string(seed));
    const MapGeometry geometry(map);
    const PoseSampler sampler(options, kRadius, geometry);
    ASSERT_EQ(sampler.Problem(), "") << seed;
    std::set<int> components;
    for (const auto& c : sampler.start_cells()) components.insert(sampler.grid().Component(c));
    for (const auto& c : sampler.goal_cells()) components.insert(sampler.grid().Component(c));
    EXPECT_EQ(components.size(), 1u) << seed;
  }
}

TEST(MapGenerator, ASeedAlwaysGivesTheSameMapAndSeedsDiffer) {
  EXPECT_EQ(MapGenerator::RoomsAndCorridor(7).SerializeAsString(), MapGenerator::RoomsAndCorridor(7).SerializeAsString());
  std::set<std::string> maps;
  std::set<bool> hall_north;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const proto::Map map = MapGenerator::RoomsAndCorridor(seed);
    proto::Map unnamed = map;
    unnamed.clear_name();
    maps.insert(unnamed.SerializeAsString());
    hall_north.insert(map.bounds().max().y() > -map.bounds().min().y());
  }
  EXPECT_EQ(maps.size(), static_cast<size_t>(kSeeds));
  EXPECT_EQ(hall_north.size(), 2u) << "the hall should lie on either side";
}

TEST(MapGenerator, AMalformedGeneratedNameIsOneClearError) {
  for (const std::string name : {"generated:", "generated:x", "generated:-1", "generated:1.5", "generated:99999999999999999999"}) {
    proto::Map map;
    std::string error;
    EXPECT_FALSE(LoadMap(name, kRadius, &map, &error)) << name;
    EXPECT_NE(error.find("'" + name + "'"), std::string::npos) << error;
    EXPECT_NE(error.find("generated:<seed>"), std::string::npos) << error;
  }
  std::string error;
  EXPECT_EQ(MapGenerator::SeedOf("train", &error), std::nullopt);
  EXPECT_EQ(error, "");
  EXPECT_EQ(MapGenerator::SeedOf("generated:18446744073709551615", &error), UINT64_MAX);
}

}  // namespace
}  // namespace lsnav::actors::sim
