#pragma once

#include <Eigen/Core>

#include <random>
#include <vector>

#include "common/math/pose2.h"

namespace lsnav::actors::slam {

// Drives scripted paths for the localisation tools: steers toward the next waypoint
// (read from the true pose, since these are scripts, not policies) at a constant speed,
// with seeded Gaussian noise on the turn rate so that no two runs are identical.
class WaypointDriver {
 public:
  /// m/s, rad/s, rad/s
  WaypointDriver(std::vector<Eigen::Vector2d> waypoints, double speed, double max_turn_rate,
                 double turn_noise, uint64_t seed);

  // The command for the current true pose; advances past reached waypoints.
  void Command(const common::Pose2& pose, double* linear_velocity, double* angular_velocity);
  bool done() const { return next_ >= waypoints_.size(); }

 private:
  std::vector<Eigen::Vector2d> waypoints_;
  size_t next_ = 0;
  double speed_;
  double max_turn_rate_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_;
};

}  // namespace lsnav::actors::slam
