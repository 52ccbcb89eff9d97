#include "actors/slam/degenerate_remap.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace lsnav::actors::slam {

common::Pose2 RemapUnobservedTranslation(const common::Pose2& guess, const common::Pose2& matched,
                                         const Eigen::Matrix3d& hessian, double sigma, double max_std_m) {
  if (max_std_m <= 0) return matched;
  // The translation block's information with the heading marginalised out (its Schur
  // complement): what the scan says about position whatever the heading turns out to be.
  Eigen::Matrix2d information = hessian.topLeftCorner<2, 2>();
  if (hessian(2, 2) > 0) {
    information -= hessian.topRightCorner<2, 1>() * hessian.bottomLeftCorner<1, 2>() / hessian(2, 2);
  }
  // std = sigma sqrt(2 / lambda) > max_std_m  <=>  lambda < 2 sigma^2 / max_std_m^2.
  const double min_information = 2 * sigma * sigma / (max_std_m * max_std_m);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(information);
  Eigen::Vector2d step = matched.position() - guess.position();
  for (int k = 0; k < 2; ++k) {
    if (eigen.eigenvalues()(k) >= min_information) continue;
    const Eigen::Vector2d direction = eigen.eigenvectors().col(k);
    step -= direction.dot(step) * direction;
  }
  return {guess.x + step.x(), guess.y + step.y(), matched.theta};
}

}  // namespace lsnav::actors::slam
