#include "actors/env/observation.h"

#include <cmath>

namespace lsnav::actors::env {

double GoalDistance(const common::Pose2& pose, const Eigen::Vector2d& goal) {
  return (goal - pose.position()).norm();
}

double GoalBearing(const common::Pose2& pose, const Eigen::Vector2d& goal) {
  const Eigen::Vector2d to = goal - pose.position();
  return common::NormalizeAngle(std::atan2(to.y(), to.x()) - pose.theta);
}

void BuildObservation(const std::vector<float>& beams, double range_max,
                      const common::Pose2& estimate, const Eigen::Vector2d& goal,
                      std::vector<float>* observation) {
  observation->resize(beams.size() + 2);
  const float scale = static_cast<float>(1.0 / range_max);
  for (size_t i = 0; i < beams.size(); ++i) (*observation)[i] = beams[i] * scale;
  (*observation)[beams.size()] = static_cast<float>(GoalDistance(estimate, goal) / kGoalDistanceScale);
  (*observation)[beams.size() + 1] = static_cast<float>(GoalBearing(estimate, goal) / M_PI);
}

}  // namespace lsnav::actors::env
