#include "actors/slam/pose_covariance.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lsnav::actors::slam {
namespace {

TEST(PoseCovariance, MatchesEquationSevenOnADiagonalHessian) {
  const Eigen::Matrix3d h = Eigen::Vector3d(200.0, 50.0, 400.0).asDiagonal();
  const PoseCovariance c = CovarianceFromHessian(h, 0.01);
  // C = (H/2)^-1 sigma^2 = diag(2e-4/200, 2e-4/50, 2e-4/400).
  const double expected = (2e-4 / 200) * (2e-4 / 50) * (2e-4 / 400);
  EXPECT_NEAR(c.det / expected, 1.0, 1e-9);
  EXPECT_NEAR(c.log10_det, std::log10(expected), 1e-9);
  EXPECT_NEAR(c.covariance_eigenvalues.maxCoeff(), 2e-4 / 50, 1e-15);
}

TEST(PoseCovariance, SingularHessianGivesLargeFiniteDet) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  h(1, 1) = 100;
  h(2, 2) = 100;  // nothing along x: a perfect corridor
  const PoseCovariance c = CovarianceFromHessian(h, 0.01);
  EXPECT_TRUE(std::isfinite(c.det));
  EXPECT_TRUE(std::isfinite(c.log10_det));
  EXPECT_GT(c.det, CovarianceFromHessian(Eigen::Matrix3d::Identity() * 100, 0.01).det * 1e6);
  const PoseCovariance none = CovarianceFromHessian(Eigen::Matrix3d::Zero(), 0.01);
  EXPECT_TRUE(std::isfinite(none.det));
  Eigen::Matrix3d nan = Eigen::Matrix3d::Constant(std::nan(""));
  EXPECT_TRUE(std::isfinite(CovarianceFromHessian(nan, 0.01).log10_det));
}

}  // namespace
}  // namespace lsnav::actors::slam
