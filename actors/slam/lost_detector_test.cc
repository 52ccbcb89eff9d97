#include "actors/slam/lost_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "actors/slam/pose_covariance.h"

namespace lsnav::actors::slam {
namespace {

constexpr double kSigma = 0.01;

// A well-constrained scan: information in every direction.
Eigen::Matrix3d RoomHessian() { return Eigen::Vector3d(4e4, 4e4, 1e4).asDiagonal(); }
// Two parallel walls along x: no information along the corridor.
Eigen::Matrix3d CorridorHessian() { return Eigen::Vector3d(0.0, 4e4, 1e4).asDiagonal(); }

// What the Localiser hands the detector for a scan with this Hessian.
PoseCovariance Scan(const Eigen::Matrix3d& hessian) { return CovarianceFromHessian(hessian, kSigma); }

proto::LostDetectorOptions Options(proto::HealthSignal signal, double threshold, int k = 1, int n = 1) {
  proto::LostDetectorOptions o;
  o.set_signal(signal);
  o.set_threshold(threshold);
  o.set_persistence_k(k);
  o.set_persistence_n(n);
  o.set_process_noise_m2_per_m(1e-3);
  o.set_process_noise_rad2_per_rad(1e-3);
  o.set_process_noise_floor(1e-7);
  o.set_initial_variance(1e-6);
  return o;
}

TEST(LostDetector, DetCIsThePapersSignal) {
  LostDetector detector(Options(proto::DET_C, 1e-15), kSigma);
  detector.Update(Scan(RoomHessian()), {}, {});
  EXPECT_DOUBLE_EQ(detector.signal(), CovarianceFromHessian(RoomHessian(), kSigma).det);
  EXPECT_FALSE(detector.lost());
  detector.Update(Scan(CorridorHessian()), {}, {});
  EXPECT_TRUE(detector.lost());
}

TEST(LostDetector, WorstStdIsTheLargestPositionStandardDeviationInMetres) {
  LostDetector detector(Options(proto::WORST_STD, 0.01), kSigma);
  // C = 2 sigma^2 H^-1: along x 2e-4 / 4e4 = 5e-9 m^2, std 7.1e-5 m.
  detector.Update(Scan(RoomHessian()), {}, {});
  EXPECT_NEAR(detector.signal(), std::sqrt(2 * kSigma * kSigma / 4e4), 1e-12);
  // A rotated corridor: the worst direction is found whatever the axes.
  const double a = 0.7;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  rotation.topLeftCorner<2, 2>() << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  Eigen::Matrix3d hessian = Eigen::Vector3d(1.0, 4e4, 1e4).asDiagonal();
  detector.Update(Scan(rotation * hessian * rotation.transpose()), {}, {});
  EXPECT_NEAR(detector.signal(), std::sqrt(2 * kSigma * kSigma / 1.0), 1e-6);
  EXPECT_TRUE(detector.lost());
}

TEST(LostDetector, PersistenceNeedsKOfTheLastNScans) {
  LostDetector detector(Options(proto::WORST_STD, 0.01, 2, 3), kSigma);
  detector.Update(Scan(CorridorHessian()), {}, {});
  EXPECT_FALSE(detector.lost());  // 1 of 1 so far
  detector.Update(Scan(RoomHessian()), {}, {});
  EXPECT_FALSE(detector.lost());  // 1 of 2
  detector.Update(Scan(CorridorHessian()), {}, {});
  EXPECT_TRUE(detector.lost());   // 2 of 3
  detector.Update(Scan(RoomHessian()), {}, {});
  EXPECT_FALSE(detector.lost());  // room, corridor, room: 1 of 3
  detector.Reset({});
  detector.Update(Scan(CorridorHessian()), {}, {});
  EXPECT_FALSE(detector.lost());  // a new episode forgets
}

TEST(LostDetector, TheFilterShrugsOffABriefWeakScanButAccumulatesAlongAFeaturelessStretch) {
  LostDetector filter(Options(proto::FILTERED_WORST_STD, 0.01), kSigma);
  LostDetector single(Options(proto::WORST_STD, 0.01), kSigma);
  filter.Reset({});
  common::Pose2 pose;
  auto drive = [&](const Eigen::Matrix3d& hessian) {
    pose.x += 0.02;  // 2 cm per scan, as the estimate moves
    filter.Update(Scan(hessian), pose, {0.02, 0.0});
    single.Update(Scan(hessian), pose, {0.02, 0.0});
  };
  for (int i = 0; i < 50; ++i) drive(RoomHessian());
  EXPECT_LT(filter.signal(), 1e-3);
  drive(CorridorHessian());  // one weak scan beside a pillar
  EXPECT_TRUE(single.lost());
  EXPECT_FALSE(filter.lost());
  EXPECT_LT(filter.signal(), 0.01);
  drive(RoomHessian());
  // A featureless stretch: the along-axis variance grows 1e-3 m^2 per metre, so std
  // 1 cm is reached after 0.1 m = 5 scans, and not before 4.
  int scans = 0;
  while (!filter.lost() && scans < 100) drive(CorridorHessian()), ++scans;
  EXPECT_GE(scans, 4);
  EXPECT_LE(scans, 6);
}

TEST(LostDetector, TheFilterFollowsTheEstimatesMotionNotTime) {
  LostDetector filter(Options(proto::FILTERED_WORST_STD, 0.01), kSigma);
  filter.Reset({});
  // Standing still in a corridor: only the 1e-7 floor accumulates (std 3e-4 m per scan^0.5).
  for (int i = 0; i < 100; ++i) filter.Update(Scan(CorridorHessian()), {}, {});
  EXPECT_LT(filter.signal(), 0.004);
  EXPECT_FALSE(filter.lost());
}

TEST(LostDetector, WithWheelOdometryTheFilterGrowsAlongACorridorWhereTheEstimateFreezes) {
  // Solution remapping holds the estimate still along a corridor while the wheels turn:
  // the estimate's own motion then says nothing happened, the odometry says 2 cm a scan.
  proto::LostDetectorOptions by_odometry = Options(proto::FILTERED_WORST_STD, 0.01);
  by_odometry.set_process_noise_source(proto::WHEEL_ODOMETRY);
  LostDetector odometry_filter(by_odometry, kSigma);
  LostDetector estimate_filter(Options(proto::FILTERED_WORST_STD, 0.01), kSigma);
  odometry_filter.Reset({});
  estimate_filter.Reset({});
  const common::Pose2 frozen;
  int scans = 0;
  while (!odometry_filter.lost() && scans < 100) {
    odometry_filter.Update(Scan(CorridorHessian()), frozen, {0.02, 0.0});
    estimate_filter.Update(Scan(CorridorHessian()), frozen, {0.02, 0.0});
    ++scans;
  }
  // 1e-3 m^2 per odometry metre: std 1 cm after 0.1 m = 5 scans, as with a moving estimate.
  EXPECT_GE(scans, 4);
  EXPECT_LE(scans, 6);
  EXPECT_FALSE(estimate_filter.lost());
  EXPECT_LT(estimate_filter.signal(), 0.002);
}

TEST(LostDetector, WithWheelOdometryTheEstimatesOwnJumpsAddNoProcessNoise) {
  proto::LostDetectorOptions by_odometry = Options(proto::FILTERED_WORST_STD, 0.01);
  by_odometry.set_process_noise_source(proto::WHEEL_ODOMETRY);
  LostDetector filter(by_odometry, kSigma);
  filter.Reset({});
  // The estimate jumps 1 m a scan while the wheels stand: only the floor accumulates.
  common::Pose2 jumping;
  for (int i = 0; i < 100; ++i) {
    jumping.x += 1.0;
    filter.Update(Scan(CorridorHessian()), jumping, {});
  }
  EXPECT_LT(filter.signal(), 0.004);
  EXPECT_FALSE(filter.lost());
}

proto::LostDetectorOptions Disagreement(double threshold, int window_scans) {
  proto::LostDetectorOptions o = Options(proto::ODOMETRY_DISAGREEMENT, threshold);
  o.set_odometry_window_scans(window_scans);
  return o;
}

// The wheels' step of 2 cm straight ahead, as the Localiser reports it.
OdometryStep Forward() { return {0.02, 0.0, Eigen::Vector2d(0.02, 0.0)}; }

TEST(LostDetector, OdometryDisagreementIsZeroWhileTheEstimateFollowsTheWheels) {
  LostDetector detector(Disagreement(0.03, 5), kSigma);
  // Heading 0.5 rad: the body step is turned into the world by the estimated heading.
  common::Pose2 estimate{1.0, 2.0, 0.5};
  detector.Reset(estimate);
  for (int i = 0; i < 20; ++i) {
    estimate.x += 0.02 * std::cos(0.5);
    estimate.y += 0.02 * std::sin(0.5);
    detector.Update(Scan(CorridorHessian()), estimate, Forward());
    EXPECT_LT(detector.signal(), 1e-12) << i;
  }
  EXPECT_FALSE(detector.lost());  // a weak Hessian alone is not a slide
}

TEST(LostDetector, OdometryDisagreementGrowsWhileTheEstimateStallsAndForgetsBeyondItsWindow) {
  LostDetector detector(Disagreement(0.05, 5), kSigma);
  common::Pose2 estimate;
  detector.Reset(estimate);
  // The estimate stalls along a corridor while the wheels go on: 2 cm of stray a scan.
  for (int i = 1; i <= 8; ++i) {
    detector.Update(Scan(RoomHessian()), estimate, Forward());
    EXPECT_NEAR(detector.signal(), 0.02 * std::min(i, 5), 1e-12) << i;
    EXPECT_EQ(detector.lost(), i >= 3) << i;
  }
  // It follows the wheels again: the stray already made stays in the estimate, but the
  // signal measures the last 5 scans' slide, so it falls back.
  for (int i = 1; i <= 5; ++i) {
    estimate.x += 0.02;
    detector.Update(Scan(RoomHessian()), estimate, Forward());
    EXPECT_NEAR(detector.signal(), 0.02 * (5 - i), 1e-12) << i;
  }
  // Estimated motion the wheels never made counts as much as motion missed.
  estimate.y += 0.07;
  detector.Update(Scan(RoomHessian()), estimate, {});
  EXPECT_NEAR(detector.signal(), 0.07, 1e-12);
  EXPECT_TRUE(detector.lost());
  detector.Reset(estimate);
  EXPECT_EQ(detector.signal(), 0.0);
}

TEST(LostDetector, OdometryDisagreementSeesARecentSlideThatAnOlderOneCancelsOverTheWindow) {
  LostDetector detector(Disagreement(0.02, 10), kSigma);
  common::Pose2 estimate;
  detector.Reset(estimate);
  const OdometryStep still{};
  // The estimate jumps 3 cm ahead of the standing wheels, holds, then jumps 3 cm back:
  // over the whole window the strays cancel, over the last scan they do not.
  estimate.x += 0.03;
  detector.Update(Scan(RoomHessian()), estimate, still);
  EXPECT_NEAR(detector.signal(), 0.03, 1e-12);
  for (int i = 0; i < 3; ++i) detector.Update(Scan(RoomHessian()), estimate, still);
  estimate.x -= 0.03;
  detector.Update(Scan(RoomHessian()), estimate, still);
  EXPECT_NEAR(detector.signal(), 0.03, 1e-12);
  EXPECT_TRUE(detector.lost());
}

TEST(LostDetector, TheOdometryGateIgnoresWeakGeometryTheEstimateTracksThrough) {
  proto::LostDetectorOptions options = Options(proto::FILTERED_WORST_STD, 0.004);
  options.set_odometry_gate_m(0.01);
  options.set_odometry_window_scans(10);
  LostDetector gated(options, kSigma);
  LostDetector ungated(Options(proto::FILTERED_WORST_STD, 0.004), kSigma);
  common::Pose2 estimate;
  gated.Reset(estimate);
  ungated.Reset(estimate);
  // Along a corridor the filter's std grows past the threshold while the estimate still
  // follows the wheels: the ungated detector fires, the gated one does not.
  for (int i = 0; i < 40; ++i) {
    estimate.x += 0.02;
    gated.Update(Scan(CorridorHessian()), estimate, Forward());
    ungated.Update(Scan(CorridorHessian()), estimate, Forward());
  }
  EXPECT_TRUE(ungated.lost());
  EXPECT_GT(gated.signal(), 0.004);
  EXPECT_FALSE(gated.lost());
  EXPECT_EQ(gated.score(), 0.0);
  // Then the estimate stalls: once it has strayed 1 cm from the wheels, LOST.
  gated.Update(Scan(CorridorHessian()), estimate, {0.005, 0.0, Eigen::Vector2d(0.005, 0.0)});
  EXPECT_FALSE(gated.lost());
  gated.Update(Scan(CorridorHessian()), estimate, Forward());
  EXPECT_NEAR(gated.odometry_disagreement(), 0.025, 1e-12);
  EXPECT_TRUE(gated.lost());
}

TEST(LostDetector, ANonFiniteHessianGivesAHugeFiniteSignal) {
  LostDetector detector(Options(proto::WORST_STD, 0.01), kSigma);
  Eigen::Matrix3d nan = Eigen::Matrix3d::Constant(std::nan(""));
  detector.Update(Scan(nan), {}, {});
  EXPECT_TRUE(std::isfinite(detector.signal()));
  EXPECT_TRUE(detector.lost());
}

}  // namespace
}  // namespace lsnav::actors::slam
