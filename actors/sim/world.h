#pragma once

#include <memory>
#include <string>

#include "actors/sim/map_geometry.h"
#include "common/math/pose2.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::sim {

// The physical world: the map's walls as static Box2D edges and a TurtleBot3 Burger as
// a dynamic circle, without gravity, driven by setting its velocity on every physics
// step (a velocity-controlled base, as the real robot's motor controller behaves).
// Box2D types stay inside world.cc. Not thread-safe; one World per environment.
class World {
 public:
  World(const proto::SimulatorOptions& simulator, const proto::RobotOptions& robot,
        const MapGeometry& geometry);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Places the robot at rest and clears the collision flag.
  void Reset(const common::Pose2& pose);

  // Sets the body-frame command held by the following Advance() calls. Returns false,
  // keeping the previous command, if it exceeds the robot's limits.
  /// m/s, rad/s
  bool SetCommand(double linear_velocity, double angular_velocity, std::string* error);

  // Simulates one scan period as physics_substeps Box2D steps.
  void Advance();

  common::Pose2 pose() const;
  // Whether the robot has touched a wall since Reset().
  bool collided() const;
  /// seconds simulated since Reset()
  double time_s() const;
  /// seconds per Advance()
  double scan_period_s() const { return simulator_.scan_period_s(); }

  // Reference scan through b2World::RayCast (the robot's own body ignored): ranges[k] is
  // the closest wall along pose.theta + k * 2pi / num_rays, or +infinity beyond max_range.
  void Box2DScan(const common::Pose2& pose, int num_rays, double max_range, float* ranges) const;

 private:
  struct Physics;
  const proto::SimulatorOptions simulator_;
  const proto::RobotOptions robot_;
  std::unique_ptr<Physics> physics_;
  double linear_velocity_ = 0;
  double angular_velocity_ = 0;
  double time_s_ = 0;
};

}  // namespace lsnav::actors::sim
