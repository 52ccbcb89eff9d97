#pragma once

#include <string>
#include <vector>

#include "actors/sim/lidar.h"
#include "actors/sim/world.h"
#include "actors/slam/localiser.h"
#include "actors/slam/waypoint_driver.h"

namespace lsnav::actors::slam {

// The localisation tools' shared loop: a robot driven along a script, scanned and
// localised once per scan period. Borrows the world, lidar and localiser it drives.
class ScriptedRobot {
 public:
  ScriptedRobot(sim::World* world, sim::Lidar* lidar, Localiser* localiser);

  // Places the robot and starts a fresh map from its first scan.
  void Start(const common::Pose2& pose);
  // One scan period along `driver`'s script; false with `error` if a command is refused.
  bool Step(WaypointDriver* driver, LocalisationEstimate* estimate, std::string* error);

  common::Pose2 truth() const { return world_->pose(); }
  bool collided() const { return world_->collided(); }

 private:
  sim::World* world_;
  sim::Lidar* lidar_;
  Localiser* localiser_;
  std::vector<float> scan_;
};

}  // namespace lsnav::actors::slam
