#include "actors/slam/scripted_robot.h"

namespace lsnav::actors::slam {

ScriptedRobot::ScriptedRobot(sim::World* world, sim::Lidar* lidar, Localiser* localiser)
    : world_(world), lidar_(lidar), localiser_(localiser) {}

void ScriptedRobot::Start(const common::Pose2& pose) {
  world_->Reset(pose);
  lidar_->Scan(pose, &scan_);
  localiser_->Reset(pose, scan_);
}

bool ScriptedRobot::Step(WaypointDriver* driver, LocalisationEstimate* estimate, std::string* error) {
  double v, w;
  driver->Command(world_->pose(), &v, &w);
  if (!world_->SetCommand(v, w, error)) return false;
  world_->Advance();
  const common::Pose2 truth = world_->pose();
  lidar_->Scan(truth, &scan_);
  *estimate = localiser_->Update(scan_, truth);
  return true;
}

}  // namespace lsnav::actors::slam
