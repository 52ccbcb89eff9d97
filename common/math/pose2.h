#pragma once

#include <Eigen/Core>

#include <cmath>

namespace lsnav::common {

// A planar pose; the value type every part passes around.
struct Pose2 {
  /// metres
  double x = 0;
  /// metres
  double y = 0;
  /// rad, counter-clockwise from +x
  double theta = 0;

  Eigen::Vector2d position() const { return {x, y}; }
};

// Wraps an angle to (-pi, pi].
inline double NormalizeAngle(double angle) {
  angle = std::fmod(angle + M_PI, 2 * M_PI);
  if (angle <= 0) angle += 2 * M_PI;
  return angle - M_PI;
}

}  // namespace lsnav::common
