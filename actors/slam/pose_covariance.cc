#include "actors/slam/pose_covariance.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace lsnav::actors::slam {

PoseCovariance CovarianceFromHessian(const Eigen::Matrix3d& hessian, double sigma) {
  PoseCovariance result;
  result.hessian = hessian;
  Eigen::Matrix3d symmetric = 0.5 * (hessian + hessian.transpose());
  if (!symmetric.allFinite()) symmetric.setZero();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(symmetric);
  result.hessian_eigenvalues = solver.eigenvalues();
  result.hessian_eigenvectors = solver.eigenvectors();
  const double sigma2 = sigma * sigma;
  result.log10_det = 0;
  for (int i = 0; i < 3; ++i) {
    const double lambda = std::max(result.hessian_eigenvalues[i], kMinHessianEigenvalue);
    result.covariance_eigenvalues[i] = 2 * sigma2 / lambda;
    result.log10_det += std::log10(result.covariance_eigenvalues[i]);
  }
  result.det = std::pow(10.0, result.log10_det);
  return result;
}

Eigen::Matrix3d CovarianceMatrix(const PoseCovariance& c) {
  return c.hessian_eigenvectors * c.covariance_eigenvalues.asDiagonal() * c.hessian_eigenvectors.transpose();
}

}  // namespace lsnav::actors::slam
