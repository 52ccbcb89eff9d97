#include "actors/slam/localisation_drive.h"

#include <random>

#include "actors/sim/clearance_grid.h"
#include "actors/sim/lidar.h"
#include "actors/sim/map_loader.h"
#include "actors/sim/pose_sampler.h"
#include "actors/sim/world.h"
#include "actors/slam/scripted_robot.h"
#include "actors/slam/waypoint_driver.h"

namespace lsnav::actors::slam {
namespace {

constexpr double kPathClearance = 0.5;  // metres: paths keep to the middle of passages, as a cautious planner would
constexpr double kWaypointSpacing = 0.3;  // metres
constexpr double kTurnNoise = 0.05;  // rad/s

}  // namespace

bool DriveLocalisation(const proto::ExperimentConfig& config, const std::string& map_name,
                       int trajectories, uint64_t seed, double give_up_error_m, int max_steps,
                       const LocaliserInstruments& instruments,
                       const std::function<void(const sim::MapGeometry&, const DriveStep&)>& visit,
                       std::string* error) {
  proto::Map map;
  if (!sim::LoadMap(map_name, config.robot().radius_m(), &map, error)) return false;
  const sim::MapGeometry geometry(map);
  const sim::PoseSampler sampler(config.env().sampler(), config.robot().radius_m(), geometry);
  const sim::ClearanceGrid paths(geometry, kPathClearance, 0.05);
  sim::World world(config.simulator(), config.robot(), geometry);
  sim::Lidar lidar(config.lidar(), geometry, seed);
  Localiser localiser(config.localisation(), config.lidar(), seed + 1, instruments);
  std::mt19937_64 rng(seed + 2);
  ScriptedRobot robot(&world, &lidar, &localiser);
  for (int t = 0; t < trajectories; ++t) {
    common::Pose2 start;
    Eigen::Vector2d goal;
    std::vector<Eigen::Vector2d> cells;
    for (int attempt = 0; attempt < 100 && cells.empty(); ++attempt) {
      if (!sampler.Sample(&rng, &start, &goal)) break;
      cells = paths.ShortestPathCells(start.position(), goal);
    }
    if (cells.empty()) {
      *error = sim::MapPath(map_name) + ": no drivable start-goal pair found";
      return false;
    }
    std::vector<Eigen::Vector2d> waypoints;
    for (const Eigen::Vector2d& c : cells) {
      if (waypoints.empty() || (c - waypoints.back()).norm() >= kWaypointSpacing) waypoints.push_back(c);
    }
    waypoints.push_back(cells.back());
    WaypointDriver driver(waypoints, config.env().actions().linear_velocity(),
                          config.robot().max_angular_velocity() / 2, kTurnNoise, rng());
    robot.Start(start);
    for (int step = 0; step < max_steps && !driver.done() && !robot.collided(); ++step) {
      LocalisationEstimate estimate;
      if (!robot.Step(&driver, &estimate, error)) return false;
      const common::Pose2 truth = robot.truth();
      visit(geometry, {truth, &estimate, &localiser, t});
      if ((estimate.pose.position() - truth.position()).norm() > give_up_error_m) break;
    }
  }
  return true;
}

}  // namespace lsnav::actors::slam
