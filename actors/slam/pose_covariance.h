#pragma once

#include <Eigen/Core>

namespace lsnav::actors::slam {

// The pose covariance of eq. 7, C = (H/2)^-1 sigma^2, from a scan-matching Hessian H in
// world units (x and y in metres, theta in radians).
struct PoseCovariance {
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  Eigen::Vector3d hessian_eigenvalues = Eigen::Vector3d::Zero();  // ascending
  Eigen::Matrix3d hessian_eigenvectors = Eigen::Matrix3d::Identity();  // columns
  Eigen::Vector3d covariance_eigenvalues = Eigen::Vector3d::Zero();
  double log10_det = 0;  // log10 det C
  double det = 0;        // det C
};

// Eigenvalues of H below this are treated as this: a singular H (no information along
// some direction) gives a very large but finite det C, never NaN or infinity.
inline constexpr double kMinHessianEigenvalue = 1e-9;

// Computes det C through H's eigen decomposition, as a sum of logarithms, so that it
// neither underflows in a well-constrained room nor overflows in a corridor.
PoseCovariance CovarianceFromHessian(const Eigen::Matrix3d& hessian, double sigma);

// C itself, from the decomposition CovarianceFromHessian already made.
Eigen::Matrix3d CovarianceMatrix(const PoseCovariance& covariance);

}  // namespace lsnav::actors::slam
