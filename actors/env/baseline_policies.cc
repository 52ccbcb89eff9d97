#include "actors/env/baseline_policies.h"

#include <algorithm>
#include <cmath>

#include "common/math/pose2.h"

namespace lsnav::actors::env {
namespace {

// Observation ranges are fractions of the 3.5 m maximum.
constexpr double kRangeMax = 3.5;        // metres
constexpr double kBlocked = 0.4;         // metres of room a direction needs
constexpr double kWindowHalfAngle = 0.5; // rad either side of a direction that must have that room
constexpr double kLookahead = 0.6;       // seconds of turning an action stands for
constexpr int kMaxHold = 15;             // steps a wandering action is held at most

// Metres of room in the direction action `a` will face after kLookahead.
double Room(const std::vector<float>& observation, double angular_velocity) {
  const int beams = static_cast<int>(observation.size()) - 2;
  const double radians_per_beam = 2 * M_PI / beams;
  const int half_window = static_cast<int>(std::round(kWindowHalfAngle / radians_per_beam));
  const int centre = static_cast<int>(std::round(angular_velocity * kLookahead / radians_per_beam));
  double room = kRangeMax;
  for (int j = centre - half_window; j <= centre + half_window; ++j) {
    room = std::min(room, observation[((j % beams) + beams) % beams] * kRangeMax);
  }
  return room;
}

}  // namespace

GoalSeekerPolicy::GoalSeekerPolicy(std::vector<double> angular_velocities)
    : angular_velocities_(std::move(angular_velocities)) {}

int GoalSeekerPolicy::Act(const std::vector<float>& observation) {
  const int beams = static_cast<int>(observation.size()) - 2;
  const double bearing = observation[beams + 1] * M_PI;
  // Each action heads the robot toward the direction it will face after kLookahead;
  // among the actions whose direction is clear, the one that ends up facing the goal
  // best wins. If none is clear, the one with the most room does.
  int best = -1, roomiest = 0;
  double best_error = 0, most_room = -1;
  for (int a = 0; a < static_cast<int>(angular_velocities_.size()); ++a) {
    const double turn = angular_velocities_[a] * kLookahead;
    const double room = Room(observation, angular_velocities_[a]);
    if (room > most_room) most_room = room, roomiest = a;
    if (room < kBlocked) continue;
    const double error = std::abs(common::NormalizeAngle(bearing - turn));
    if (best < 0 || error < best_error) best = a, best_error = error;
  }
  return best >= 0 ? best : roomiest;
}

WanderPolicy::WanderPolicy(std::vector<double> angular_velocities, uint64_t seed)
    : angular_velocities_(std::move(angular_velocities)), rng_(seed) {}

int WanderPolicy::Act(const std::vector<float>& observation) {
  const int n = static_cast<int>(angular_velocities_.size());
  if (hold_ > 0 && Room(observation, angular_velocities_[action_]) >= kBlocked) {
    --hold_;
    return action_;
  }
  std::vector<int> clear;
  int roomiest = 0;
  double most_room = -1;
  for (int a = 0; a < n; ++a) {
    const double room = Room(observation, angular_velocities_[a]);
    if (room > most_room) most_room = room, roomiest = a;
    if (room >= kBlocked) clear.push_back(a);
  }
  if (clear.empty()) {
    hold_ = 0;
    return action_ = roomiest;
  }
  action_ = clear[std::uniform_int_distribution<size_t>(0, clear.size() - 1)(rng_)];
  hold_ = std::uniform_int_distribution<int>(0, kMaxHold - 1)(rng_);
  return action_;
}

RandomPolicy::RandomPolicy(int num_actions, uint64_t seed) : rng_(seed), pick_(0, num_actions - 1) {}

int RandomPolicy::Act(const std::vector<float>&) { return pick_(rng_); }

std::unique_ptr<Policy> MakeBaselinePolicy(const std::string& name, const std::vector<double>& angular_velocities,
                                           uint64_t seed, std::string* error) {
  if (name == "goal_seeker") return std::make_unique<GoalSeekerPolicy>(angular_velocities);
  if (name == "wander") return std::make_unique<WanderPolicy>(angular_velocities, seed);
  if (name == "random") return std::make_unique<RandomPolicy>(static_cast<int>(angular_velocities.size()), seed);
  *error = "--policy: unknown policy '" + name + "' (goal_seeker, wander or random)";
  return nullptr;
}

}  // namespace lsnav::actors::env
