#include "actors/sim/world.h"

#include <gtest/gtest.h>

#include <random>

#include "actors/sim/map_loader.h"
#include "actors/sim/pose_sampler.h"
#include "actors/sim/sim_test_maps.h"
#include "common/config/experiment_config.h"

namespace lsnav::actors::sim {
namespace {

class WorldTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, {}, &config_, &error));
  }
  void Drive(World* world, double v, double w, int periods) {
    std::string error;
    ASSERT_TRUE(world->SetCommand(v, w, &error)) << error;
    for (int i = 0; i < periods; ++i) world->Advance();
  }
  proto::ExperimentConfig config_;
};

TEST_F(WorldTest, StraightDriveMatchesCommandedSpeed) {
  const MapGeometry geometry(BoxRoom(10, 10));
  World world(config_.simulator(), config_.robot(), geometry);
  world.Reset({2.0, 5.0, 0.3});
  Drive(&world, 0.1, 0.0, 50);  // 10 s
  EXPECT_NEAR(world.time_s(), 10.0, 1e-9);
  EXPECT_NEAR(world.pose().x, 2.0 + 1.0 * std::cos(0.3), 1e-4);
  EXPECT_NEAR(world.pose().y, 5.0 + 1.0 * std::sin(0.3), 1e-4);
  EXPECT_NEAR(world.pose().theta, 0.3, 1e-5);
  EXPECT_FALSE(world.collided());
}

TEST_F(WorldTest, TurnInPlaceMatchesCommandedRate) {
  const MapGeometry geometry(BoxRoom(10, 10));
  World world(config_.simulator(), config_.robot(), geometry);
  world.Reset({5.0, 5.0, 0.0});
  Drive(&world, 0.0, 1.5, 5);  // 1 s
  EXPECT_NEAR(world.pose().theta, 1.5, 1e-5);
  EXPECT_NEAR(world.pose().x, 5.0, 1e-6);
  EXPECT_NEAR(world.pose().y, 5.0, 1e-6);
}

TEST_F(WorldTest, ArcMatchesUnicycleKinematics) {
  const MapGeometry geometry(BoxRoom(10, 10));
  World world(config_.simulator(), config_.robot(), geometry);
  world.Reset({5.0, 5.0, 0.0});
  const double v = 0.1, w = 0.75, t = 2.0;
  Drive(&world, v, w, 10);
  // Exact arc: radius v/w, swept angle w t.
  EXPECT_NEAR(world.pose().x, 5.0 + v / w * std::sin(w * t), 2e-3);
  EXPECT_NEAR(world.pose().y, 5.0 + v / w * (1 - std::cos(w * t)), 2e-3);
  EXPECT_NEAR(world.pose().theta, w * t, 1e-5);
}

TEST_F(WorldTest, DriveIntoWallIsACollision) {
  const MapGeometry geometry(BoxRoom(2, 2));
  World world(config_.simulator(), config_.robot(), geometry);
  world.Reset({1.0, 1.0, 0.0});
  Drive(&world, 0.2, 0.0, 30);  // 6 s at 0.2 m/s: the wall is 0.895 m away
  EXPECT_TRUE(world.collided());
  EXPECT_LT(world.pose().x, 2.0 - config_.robot().radius_m() + 1e-2);  // stopped at the wall
  world.Reset({1.0, 1.0, 0.0});
  EXPECT_FALSE(world.collided());
}

TEST_F(WorldTest, RejectsCommandsBeyondRobotLimits) {
  const MapGeometry geometry(BoxRoom(2, 2));
  World world(config_.simulator(), config_.robot(), geometry);
  std::string error;
  EXPECT_FALSE(world.SetCommand(0.3, 0.0, &error));
  EXPECT_EQ(error, "linear velocity 0.3 m/s exceeds the robot's 0.22 m/s");
  EXPECT_FALSE(world.SetCommand(0.1, -3.0, &error));
  EXPECT_EQ(error, "angular velocity -3 rad/s exceeds the robot's 2.84 rad/s");
  EXPECT_TRUE(world.SetCommand(0.22, -2.84, &error));
}

// Samples a start, then drives random commands; returns every pose.
std::vector<common::Pose2> RandomDrive(const proto::ExperimentConfig& config, uint64_t seed) {
  proto::Map map;
  std::string error;
  EXPECT_TRUE(LoadMap("train", config.robot().radius_m(), &map, &error)) << error;
  const MapGeometry geometry(map);
  const PoseSampler sampler(config.env().sampler(), config.robot().radius_m(), geometry);
  World world(config.simulator(), config.robot(), geometry);
  std::mt19937_64 rng(seed);
  common::Pose2 start;
  Eigen::Vector2d goal;
  EXPECT_TRUE(sampler.Sample(&rng, &start, &goal));
  world.Reset(start);
  std::vector<common::Pose2> poses;
  std::uniform_int_distribution<int> action(0, 4);
  for (int i = 0; i < 300 && !world.collided(); ++i) {
    EXPECT_TRUE(world.SetCommand(0.1, config.env().actions().angular_velocities(action(rng)), &error));
    world.Advance();
    poses.push_back(world.pose());
  }
  return poses;
}

TEST_F(WorldTest, SameSeedGivesSameTrajectory) {
  const auto a = RandomDrive(config_, 11), b = RandomDrive(config_, 11), c = RandomDrive(config_, 12);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].theta, b[i].theta);
  }
  EXPECT_NE(a.front().x, c.front().x);
}

}  // namespace
}  // namespace lsnav::actors::sim
