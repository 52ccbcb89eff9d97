#include "actors/sim/detour_starts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "actors/sim/map_loader.h"

namespace lsnav::actors::sim {
namespace {

constexpr double kRadius = 0.105;
constexpr double kCell = 0.1;

// A map's sampler, its free space, and the same with its UNSAFE regions blocked (what
// TRUE_SAFE_GEODESIC's path keeps out of), with detour starts within `radius` of them.
struct DetourWorld {
  explicit DetourWorld(const std::string& name, double radius = 3) : map(Load(name)), geometry(map) {
    proto::SamplerOptions options;
    options.set_clearance_margin_m(0.1);
    options.set_min_start_goal_distance_m(1.0);
    sampler.emplace(options, kRadius, geometry);
    open.emplace(geometry, kRadius, kCell);
    shaping.emplace(geometry, kRadius, kCell, [this](const Eigen::Vector2d& c) { return geometry.InRegion(c, proto::UNSAFE); });
    detours.emplace(*sampler, *open, *shaping, radius);
  }
  static proto::Map Load(const std::string& name) {
    proto::Map map;
    std::string error;
    EXPECT_TRUE(LoadMap(name, kRadius, &map, &error)) << error;
    return map;
  }
  proto::Map map;
  MapGeometry geometry;
  std::optional<PoseSampler> sampler;
  std::optional<ClearanceGrid> open, shaping;
  std::optional<DetourStarts> detours;
};

TEST(DetourStarts, StartNearTheCorridorsMouthFacingItWithTheGoalBeyond) {
  const DetourWorld world("corridor");
  ASSERT_FALSE(world.detours->empty());
  std::mt19937_64 rng(5);
  int west_of_corridor = 0;
  for (int i = 0; i < 200; ++i) {
    common::Pose2 start;
    Eigen::Vector2d goal;
    ASSERT_TRUE(world.detours->Sample(&rng, &start, &goal));
    const Eigen::Vector2d s = start.position();
    EXPECT_TRUE(world.geometry.InRegion(s, proto::SPAWN));
    EXPECT_TRUE(world.geometry.InRegion(goal, proto::GOAL));
    EXPECT_TRUE(world.sampler->Clear(s) && world.sampler->Clear(goal));
    EXPECT_FALSE(world.geometry.InRegion(s, proto::UNSAFE));
    // The corridor runs x 4-14, y 1.4-2.6 between room A (x < 4) and room B (x > 14).
    const bool west = s.x() < 4;
    west_of_corridor += west;
    const Eigen::Vector2d mouth(west ? 4 : 14, 2);
    EXPECT_LE((mouth - s).norm(), 3 + 0.6 + 0.1) << "start " << s.transpose();
    // It faces into the corridor: within 60 degrees of the way to a point 1 m inside it.
    const Eigen::Vector2d inside(west ? 5 : 13, 2);
    const Eigen::Vector2d facing(std::cos(start.theta), std::sin(start.theta));
    EXPECT_GT(facing.dot((inside - s).normalized()), 0.5) << "start " << s.transpose() << " theta " << start.theta;
    // The shortest way is through the corridor; the shaping's is round it.
    bool through = false;
    for (const Eigen::Vector2d& c : world.open->ShortestPathCells(s, goal)) {
      through = through || world.geometry.InRegion(c, proto::UNSAFE);
    }
    EXPECT_TRUE(through) << "start " << s.transpose() << " goal " << goal.transpose();
    EXPECT_TRUE(std::isfinite(world.shaping->ShortestPath(s, goal)));
  }
  // Both mouths are used.
  EXPECT_GT(west_of_corridor, 50);
  EXPECT_LT(west_of_corridor, 150);
}

TEST(DetourStarts, TheRadiusBoundsHowFarFromThePlaceTheyStart) {
  const DetourWorld world("corridor", 0.8);
  std::mt19937_64 rng(8);
  for (int i = 0; i < 100; ++i) {
    common::Pose2 start;
    Eigen::Vector2d goal;
    ASSERT_TRUE(world.detours->Sample(&rng, &start, &goal));
    const double x = start.x;
    // Within 0.8 m of the corridor's cells, plus a cell and the sampler's jitter.
    EXPECT_GT(x < 4 ? x : 18 - x, 4 - 0.8 - 0.2) << start.x;
  }
}

TEST(DetourStarts, AMapWithNothingToDetourRoundHasNone) {
  const DetourWorld world("open_room");
  EXPECT_TRUE(world.detours->empty());
  std::mt19937_64 rng(1);
  common::Pose2 start;
  Eigen::Vector2d goal;
  EXPECT_FALSE(world.detours->Sample(&rng, &start, &goal));
}

TEST(DetourStarts, SameSeedSameStarts) {
  const DetourWorld world("train");
  std::mt19937_64 a(4), b(4);
  for (int i = 0; i < 10; ++i) {
    common::Pose2 sa, sb;
    Eigen::Vector2d ga, gb;
    ASSERT_TRUE(world.detours->Sample(&a, &sa, &ga));
    ASSERT_TRUE(world.detours->Sample(&b, &sb, &gb));
    EXPECT_EQ(sa.x, sb.x);
    EXPECT_EQ(sa.theta, sb.theta);
    EXPECT_EQ(ga, gb);
  }
}

}  // namespace
}  // namespace lsnav::actors::sim
