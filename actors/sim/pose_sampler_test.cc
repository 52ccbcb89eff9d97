#include "actors/sim/pose_sampler.h"

#include <gtest/gtest.h>

#include "actors/sim/map_loader.h"

namespace lsnav::actors::sim {
namespace {

TEST(PoseSampler, SamplesAreClearApartConnectedAndInRegions) {
  proto::Map map;
  std::string error;
  ASSERT_TRUE(LoadMap("train", 0.105, &map, &error)) << error;
  const MapGeometry geometry(map);
  proto::SamplerOptions options;
  options.set_clearance_margin_m(0.1);
  options.set_min_start_goal_distance_m(2.0);
  const PoseSampler sampler(options, 0.105, geometry);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 200; ++i) {
    common::Pose2 start;
    Eigen::Vector2d goal;
    ASSERT_TRUE(sampler.Sample(&rng, &start, &goal));
    EXPECT_GT(geometry.DistanceToNearestWall(start.position()), 0.205);
    EXPECT_GT(geometry.DistanceToNearestWall(goal), 0.205);
    EXPECT_FALSE(geometry.InsideSolid(start.position()));
    EXPECT_GE((start.position() - goal).norm(), 2.0);
    EXPECT_TRUE(geometry.InRegion(start.position(), proto::SPAWN));
    EXPECT_TRUE(geometry.InRegion(goal, proto::GOAL));
    EXPECT_TRUE(std::isfinite(sampler.grid().ShortestPath(start.position(), goal)));
  }
}

TEST(PoseSampler, SameSeedSameSamples) {
  proto::Map map;
  std::string error;
  ASSERT_TRUE(LoadMap("open_room", 0.105, &map, &error)) << error;
  const MapGeometry geometry(map);
  proto::SamplerOptions options;
  options.set_min_start_goal_distance_m(1.0);
  const PoseSampler sampler(options, 0.105, geometry);
  std::mt19937_64 a(9), b(9);
  for (int i = 0; i < 20; ++i) {
    common::Pose2 sa, sb;
    Eigen::Vector2d ga, gb;
    ASSERT_TRUE(sampler.Sample(&a, &sa, &ga));
    ASSERT_TRUE(sampler.Sample(&b, &sb, &gb));
    EXPECT_EQ(sa.x, sb.x);
    EXPECT_EQ(sa.theta, sb.theta);
    EXPECT_EQ(ga, gb);
  }
}

}  // namespace
}  // namespace lsnav::actors::sim
