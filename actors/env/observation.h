#pragma once

#include <Eigen/Core>

#include <vector>

#include "common/math/pose2.h"

namespace lsnav::actors::env {

// Divides d_g so that typical goal distances land in [0, 2]; not clipped.
inline constexpr double kGoalDistanceScale = 10.0;  // metres

// The agent's state (the paper's 74 floats by default), identical in training and
// evaluation:
//   [0, num_beams): beam ranges / range_max, in (0, 1];
//   num_beams:      d_g / 10 m, the goal's distance from the *estimated* position;
//   num_beams + 1:  beta / pi, the goal's bearing from the *estimated* heading, in (-1, 1].
void BuildObservation(const std::vector<float>& beams, double range_max,
                      const common::Pose2& estimate, const Eigen::Vector2d& goal,
                      std::vector<float>* observation);

// The goal's distance and bearing (rad, in (-pi, pi]) as seen from `pose`.
double GoalDistance(const common::Pose2& pose, const Eigen::Vector2d& goal);
double GoalBearing(const common::Pose2& pose, const Eigen::Vector2d& goal);

}  // namespace lsnav::actors::env
