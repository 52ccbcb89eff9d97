#pragma once

#include <Eigen/Core>

#include "common/math/pose2.h"

namespace lsnav::actors::slam {

// Solution remapping (Zhang, Kaess and Singh, ICRA 2016): along a translation direction
// the scan does not observe, the matcher's answer is only noise and grid artefacts, so
// the estimate keeps its guess there instead of following them. Without odometry the
// guess is the last estimate, so the estimate freezes along a featureless corridor and
// its error grows with the distance travelled, as Hector's does, instead of jittering
// by centimetres from scan to scan.
//
// `hessian` is the scan's point-to-line Hessian at `matched` (x, y in metres, theta in
// radians). A direction is unobserved where the marginal position standard deviation
// along it, sigma * sqrt(2 / lambda) with lambda the eigenvalue of H's translation
// block once theta is marginalised out, exceeds max_std_m. The heading is kept as matched.
common::Pose2 RemapUnobservedTranslation(const common::Pose2& guess, const common::Pose2& matched,
                                         const Eigen::Matrix3d& hessian, double sigma, double max_std_m);

}  // namespace lsnav::actors::slam
