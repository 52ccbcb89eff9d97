#include "actors/slam/point_to_line.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "actors/sim/lidar.h"
#include "actors/sim/map_loader.h"
#include "actors/slam/pose_covariance.h"
#include "common/config/experiment_config.h"

namespace lsnav::actors::slam {
namespace {

// The point-to-line Hessian of a noisy scan from `pose` on a shipped map.
Eigen::Matrix3d HessianAt(const std::string& map_name, const common::Pose2& pose, uint64_t seed) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, {}, &config, &error));
  proto::Map map;
  EXPECT_TRUE(sim::LoadMap(map_name, 0.105, &map, &error)) << error;
  const sim::MapGeometry geometry(map);
  sim::Lidar lidar(config.lidar(), geometry, seed);
  std::vector<float> ranges;
  lidar.Scan(pose, &ranges);
  std::vector<ScanPoint> points;
  ExtractScanPoints(ranges, BeamDirections(static_cast<int>(ranges.size())), config.lidar().range_min_m(),
                    config.lidar().range_max_m(), &points);
  return PointToLineHessian(points, EstimateNormals(points), pose);
}

TEST(PointToLine, SymmetricCorridorLosesAlongAxisInformation) {
  // The middle of room_corridor's corridor, which runs along x.
  for (uint64_t seed : {1, 2, 3}) {
    const Eigen::Matrix3d h = HessianAt("room_corridor", {12.0, 2.5, 0.2}, seed);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(h);
    // The eigenvector most aligned with x is the along-axis direction, with y the cross axis.
    int along = 0, cross = 0;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(solver.eigenvectors()(0, i)) > std::abs(solver.eigenvectors()(0, along))) along = i;
      if (std::abs(solver.eigenvectors()(1, i)) > std::abs(solver.eigenvectors()(1, cross))) cross = i;
    }
    ASSERT_NE(along, cross);
    const double ratio = solver.eigenvalues()[along] / solver.eigenvalues()[cross];
    EXPECT_LT(ratio, 1e-3) << "seed " << seed;
    EXPECT_GT(solver.eigenvalues()[cross], 50.0);  // the walls still pin the cross axis
  }
}

TEST(PointToLine, CorridorDetIsFarAboveRoomDet) {
  const double room = CovarianceFromHessian(HessianAt("room_corridor", {2.5, 2.5, 0.0}, 1), 0.01).log10_det;
  const double corridor = CovarianceFromHessian(HessianAt("room_corridor", {12.0, 2.5, 0.0}, 1), 0.01).log10_det;
  EXPECT_GT(corridor - room, 2.0);  // more than a hundredfold
}

TEST(PointToLine, NormalsOfAStraightWallAreItsNormal) {
  std::vector<ScanPoint> points;
  for (int k = 0; k < 40; ++k) {
    const double a = (k - 20) * M_PI / 180;
    points.push_back({Eigen::Vector2d(1.0, std::tan(a)), k});
  }
  const auto normals = EstimateNormals(points);
  for (const Eigen::Vector2d& n : normals) EXPECT_NEAR(std::abs(n.x()), 1.0, 1e-9);
}

}  // namespace
}  // namespace lsnav::actors::slam
