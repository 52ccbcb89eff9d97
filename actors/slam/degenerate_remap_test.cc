#include "actors/slam/degenerate_remap.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lsnav::actors::slam {
namespace {

constexpr double kSigma = 0.01;
const common::Pose2 kGuess{1.0, 2.0, 0.1};
const common::Pose2 kMatched{1.3, 2.05, 0.12};

TEST(RemapUnobservedTranslation, CorridorKeepsTheGuessAlongItsAxisOnly) {
  // Information on y and theta only: a corridor along x.
  const Eigen::Matrix3d corridor = Eigen::Vector3d(0.0, 400.0, 400.0).asDiagonal();
  const common::Pose2 pose = RemapUnobservedTranslation(kGuess, kMatched, corridor, kSigma, 0.02);
  EXPECT_DOUBLE_EQ(pose.x, kGuess.x);
  EXPECT_NEAR(pose.y, kMatched.y, 1e-12);
  EXPECT_DOUBLE_EQ(pose.theta, kMatched.theta);
}

TEST(RemapUnobservedTranslation, WellConstrainedScanOrZeroLimitFollowsTheMatcher) {
  // std = 0.01 * sqrt(2 / 400) = 0.7 mm in every direction, below 2 cm.
  const Eigen::Matrix3d room = Eigen::Matrix3d::Identity() * 400;
  const common::Pose2 pose = RemapUnobservedTranslation(kGuess, kMatched, room, kSigma, 0.02);
  EXPECT_NEAR(pose.x, kMatched.x, 1e-12);
  EXPECT_NEAR(pose.y, kMatched.y, 1e-12);
  const Eigen::Matrix3d corridor = Eigen::Vector3d(0.0, 400.0, 400.0).asDiagonal();
  const common::Pose2 off = RemapUnobservedTranslation(kGuess, kMatched, corridor, kSigma, 0.0);
  EXPECT_DOUBLE_EQ(off.x, kMatched.x);
}

TEST(RemapUnobservedTranslation, ObliqueCorridorIsRemappedAlongItsOwnAxis) {
  // A corridor along (1, 1)/sqrt2: information only across it, n = (1, -1)/sqrt2.
  const Eigen::Vector3d across(M_SQRT1_2, -M_SQRT1_2, 0.0);
  Eigen::Matrix3d h = 800 * across * across.transpose();
  h(2, 2) = 400;
  const common::Pose2 matched{kGuess.x + 0.2, kGuess.y + 0.2 + 0.02, kGuess.theta};
  const common::Pose2 pose = RemapUnobservedTranslation(kGuess, matched, h, kSigma, 0.02);
  // The along-axis part of the (0.2, 0.22) step is dropped; the across part is kept.
  const Eigen::Vector2d step = pose.position() - kGuess.position();
  EXPECT_NEAR(step.x() + step.y(), 0.0, 1e-12);
  EXPECT_NEAR(step.y() - step.x(), 0.02, 1e-12);
}

TEST(RemapUnobservedTranslation, HeadingCoupledPositionIsMarginalisedFirst) {
  // x is observed only through its coupling with theta: H's x entry alone looks strong,
  // but once theta is marginalised out nothing is left along x.
  Eigen::Matrix3d h;
  h << 400, 0, 400,  //
      0, 400, 0,     //
      400, 0, 400;
  const common::Pose2 pose = RemapUnobservedTranslation(kGuess, kMatched, h, kSigma, 0.02);
  EXPECT_NEAR(pose.x, kGuess.x, 1e-9);
  EXPECT_NEAR(pose.y, kMatched.y, 1e-9);
}

}  // namespace
}  // namespace lsnav::actors::slam
