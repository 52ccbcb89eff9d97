#include "actors/slam/scan_matcher.h"

#include <gtest/gtest.h>

#include "actors/sim/lidar.h"
#include "actors/sim/map_loader.h"
#include "common/config/experiment_config.h"

namespace lsnav::actors::slam {
namespace {

class ScanMatcherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, {}, &config_, &error));
    ASSERT_TRUE(sim::LoadMap("room_corridor", 0.105, &map_, &error)) << error;
    geometry_ = std::make_unique<sim::MapGeometry>(map_);
  }

  // The hit points of a noisy scan from `pose`, in the robot frame.
  std::vector<Eigen::Vector2d> Points(const common::Pose2& pose, uint64_t seed) const {
    sim::Lidar lidar(config_.lidar(), *geometry_, seed);
    std::vector<float> ranges;
    lidar.Scan(pose, &ranges);
    std::vector<Eigen::Vector2d> points;
    for (int k = 0; k < static_cast<int>(ranges.size()); ++k) {
      if (ranges[k] <= config_.lidar().range_min_m() || ranges[k] >= config_.lidar().range_max_m()) continue;
      const double a = k * 2 * M_PI / ranges.size();
      points.emplace_back(ranges[k] * std::cos(a), ranges[k] * std::sin(a));
    }
    return points;
  }

  proto::ExperimentConfig config_;
  proto::Map map_;
  std::unique_ptr<sim::MapGeometry> geometry_;
};

TEST_F(ScanMatcherTest, ConvergesFromOffsetsInAFeatureRichRoom) {
  const common::Pose2 truth{2.5, 2.2, 0.4};
  ScanMatcher matcher(config_.localisation().scan_matcher());
  matcher.Reset(truth, Points(truth, 1));
  for (int i = 0; i < 5; ++i) matcher.MaybeUpdateMap(Points(truth, 10 + i), truth);  // below thresholds
  const auto points = Points(truth, 2);
  for (double dx : {-0.1, 0.1}) {
    for (double dy : {-0.1, 0.1}) {
      for (double dtheta : {-5.0, 5.0}) {
        const common::Pose2 guess{truth.x + dx, truth.y + dy, truth.theta + dtheta * M_PI / 180};
        const MatchResult result = matcher.Match(points, guess);
        EXPECT_LT((result.pose.position() - truth.position()).norm(), 0.01)
            << "from offset " << dx << ", " << dy << ", " << dtheta << " deg";
        EXPECT_LT(std::abs(common::NormalizeAngle(result.pose.theta - truth.theta)), 0.5 * M_PI / 180)
            << "from offset " << dx << ", " << dy << ", " << dtheta << " deg";
      }
    }
  }
}

TEST_F(ScanMatcherTest, MapUpdatesOnlyPastThresholds) {
  const auto& options = config_.localisation().scan_matcher();
  ScanMatcher matcher(options);
  const common::Pose2 start{2.5, 2.2, 0.0};
  matcher.Reset(start, Points(start, 1));
  const common::Pose2 near{start.x + 0.9 * options.map_update_distance_m(), start.y, 0.0};
  EXPECT_FALSE(matcher.MaybeUpdateMap(Points(near, 2), near));
  const common::Pose2 far{start.x + 1.1 * options.map_update_distance_m(), start.y, 0.0};
  EXPECT_TRUE(matcher.MaybeUpdateMap(Points(far, 3), far));
  // Thresholds are measured from the last update, not from the start.
  EXPECT_FALSE(matcher.MaybeUpdateMap(Points(far, 4), far));
  const common::Pose2 turned{far.x, far.y, 1.1 * options.map_update_angle_rad()};
  EXPECT_TRUE(matcher.MaybeUpdateMap(Points(turned, 5), turned));
}

}  // namespace
}  // namespace lsnav::actors::slam
