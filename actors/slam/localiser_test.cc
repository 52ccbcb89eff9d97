#include "actors/slam/localiser.h"

#include <gtest/gtest.h>

#include <optional>

#include "actors/sim/lidar.h"
#include "actors/sim/map_loader.h"
#include "actors/sim/world.h"
#include "actors/slam/scripted_robot.h"
#include "actors/slam/waypoint_driver.h"
#include "common/config/experiment_config.h"

namespace lsnav::actors::slam {
namespace {

// What one drive from room_corridor's room to the far end of its 14 m featureless
// corridor shows of the detector: where it first fired, and the true error then and at
// the end.
struct CorridorDrive {
  std::optional<double> onset_x;  // true x of the first LOST scan
  double error_at_onset_m = 0;
  double final_error_m = 0;
};

class LocaliserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, {}, &config_, &error)) << error;
    ASSERT_TRUE(sim::LoadMap("room_corridor", config_.robot().radius_m(), &map_, &error)) << error;
    geometry_ = std::make_unique<sim::MapGeometry>(map_);
    // Solution remapping: the estimate keeps its guess along the corridor's axis.
    config_.mutable_localisation()->set_unobserved_direction_std_m(0.02);
  }

  CorridorDrive Drive(proto::ProcessNoiseSource source) {
    proto::LocalisationOptions options = config_.localisation();
    options.mutable_lost_detector()->set_process_noise_source(source);
    sim::World world(config_.simulator(), config_.robot(), *geometry_);
    sim::Lidar lidar(config_.lidar(), *geometry_, 3);
    Localiser localiser(options, config_.lidar(), 4);
    ScriptedRobot robot(&world, &lidar, &localiser);
    WaypointDriver driver({{4.0, 2.5}, {17.0, 2.5}}, config_.env().actions().linear_velocity(), 1.0, 0.0, 5);
    robot.Start({2.5, 2.5, 0.0});
    CorridorDrive drive;
    LocalisationEstimate estimate;
    std::string error;
    for (int step = 0; step < 3000 && !driver.done(); ++step) {
      EXPECT_TRUE(robot.Step(&driver, &estimate, &error)) << error;
      EXPECT_FALSE(robot.collided());
      const double position_error = (estimate.pose.position() - robot.truth().position()).norm();
      if (estimate.lost && !drive.onset_x) {
        drive.onset_x = robot.truth().x;
        drive.error_at_onset_m = position_error;
      }
      drive.final_error_m = position_error;
    }
    EXPECT_TRUE(driver.done());
    return drive;
  }

  proto::ExperimentConfig config_;
  proto::Map map_;
  std::unique_ptr<sim::MapGeometry> geometry_;
};

TEST_F(LocaliserTest, WithWheelOdometryTheFrozenEstimatesCorridorIsFlaggedBeforeItsErrorGrows) {
  const CorridorDrive drive = Drive(proto::WHEEL_ODOMETRY);
  ASSERT_TRUE(drive.onset_x.has_value());
  EXPECT_GT(*drive.onset_x, 5.0);  // inside the corridor, not in the room
  EXPECT_LT(drive.error_at_onset_m, 0.05);
  // It was a real failure: frozen along the axis, the estimate falls metres behind.
  EXPECT_GT(drive.final_error_m, 1.0);
}

}  // namespace
}  // namespace lsnav::actors::slam
