#include "actors/slam/waypoint_driver.h"

#include <algorithm>
#include <cmath>

namespace lsnav::actors::slam {
namespace {

constexpr double kReached = 0.15;      // metres
constexpr double kSteeringGain = 2.0;  // rad/s per rad of heading error

}  // namespace

WaypointDriver::WaypointDriver(std::vector<Eigen::Vector2d> waypoints, double speed,
                               double max_turn_rate, double turn_noise, uint64_t seed)
    : waypoints_(std::move(waypoints)),
      speed_(speed),
      max_turn_rate_(max_turn_rate),
      rng_(seed),
      noise_(0.0, turn_noise) {}

void WaypointDriver::Command(const common::Pose2& pose, double* linear_velocity,
                             double* angular_velocity) {
  while (!done() && (waypoints_[next_] - pose.position()).norm() < kReached) ++next_;
  if (done()) {
    *linear_velocity = *angular_velocity = 0;
    return;
  }
  const Eigen::Vector2d to = waypoints_[next_] - pose.position();
  const double error = common::NormalizeAngle(std::atan2(to.y(), to.x()) - pose.theta);
  *angular_velocity = std::clamp(kSteeringGain * error + noise_(rng_), -max_turn_rate_, max_turn_rate_);
  // Turn on the spot when facing away, so tight corners do not brush walls.
  *linear_velocity = std::abs(error) > 1.0 ? 0.0 : speed_;
}

}  // namespace lsnav::actors::slam
