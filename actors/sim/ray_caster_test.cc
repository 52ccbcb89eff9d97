#include "actors/sim/ray_caster.h"

#include <gtest/gtest.h>

#include <random>

#include "actors/sim/map_loader.h"
#include "actors/sim/pose_sampler.h"
#include "actors/sim/sim_test_maps.h"
#include "actors/sim/world.h"
#include "common/config/experiment_config.h"

namespace lsnav::actors::sim {
namespace {

// Distance from (x, y) along `angle` to the walls of the box [0, w] x [0, h].
double AnalyticBoxRange(double x, double y, double angle, double w, double h) {
  const double c = std::cos(angle), s = std::sin(angle);
  double best = std::numeric_limits<double>::infinity();
  if (c > 1e-12) best = std::min(best, (w - x) / c);
  if (c < -1e-12) best = std::min(best, -x / c);
  if (s > 1e-12) best = std::min(best, (h - y) / s);
  if (s < -1e-12) best = std::min(best, -y / s);
  return best;
}

TEST(RayCaster, MatchesAnalyticDistancesInABoxRoom) {
  const MapGeometry geometry(BoxRoom(4.0, 3.0));
  const RayCaster caster(geometry, 360);
  std::vector<float> ranges(360);
  for (const common::Pose2& pose : {common::Pose2{2.0, 1.5, 0.0}, common::Pose2{0.5, 0.7, 0.3},
                                    common::Pose2{3.6, 2.5, -2.0}, common::Pose2{1.0, 2.9, 3.1}}) {
    caster.Cast(pose, 100.0, ranges.data());
    for (int k = 0; k < 360; ++k) {
      const double angle = pose.theta + k * 2 * M_PI / 360;
      EXPECT_NEAR(ranges[k], AnalyticBoxRange(pose.x, pose.y, angle, 4.0, 3.0), 1e-3)
          << "ray " << k << " from (" << pose.x << ", " << pose.y << ")";
    }
  }
}

TEST(RayCaster, ReportsNoHitBeyondMaxRange) {
  const MapGeometry geometry(BoxRoom(10.0, 10.0));
  const RayCaster caster(geometry, 8);
  std::vector<float> ranges(8);
  std::vector<int> ids(8);
  caster.Cast({5.0, 5.0, 0.0}, 3.5, ranges.data(), ids.data());
  for (int k = 0; k < 8; ++k) {
    EXPECT_TRUE(std::isinf(ranges[k]));
    EXPECT_EQ(ids[k], -1);
  }
}

TEST(RayCaster, AgreesWithBox2DOnRandomPosesInEveryShippedMap) {
  proto::ExperimentConfig config;
  std::string error;
  ASSERT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, {}, &config, &error));
  std::mt19937_64 rng(7);
  for (const std::string& name : ShippedMapNames()) {
    proto::Map map;
    ASSERT_TRUE(LoadMap(name, config.robot().radius_m(), &map, &error)) << error;
    const MapGeometry geometry(map);
    const RayCaster caster(geometry, 360);
    const World world(config.simulator(), config.robot(), geometry);
    const PoseSampler sampler(config.env().sampler(), config.robot().radius_m(), geometry);
    std::vector<float> ours(360), box2d(360);
    int compared = 0;
    for (int trial = 0; trial < 25; ++trial) {
      common::Pose2 pose;
      Eigen::Vector2d goal;
      ASSERT_TRUE(sampler.Sample(&rng, &pose, &goal)) << name;
      caster.Cast(pose, 3.5, ours.data());
      world.Box2DScan(pose, 360, 3.5, box2d.data());
      for (int k = 0; k < 360; ++k) {
        if (std::isinf(ours[k]) || std::isinf(box2d[k])) {
          // Box2D works in float: a grazing hit right at max range may fall either side.
          EXPECT_TRUE(std::isinf(ours[k]) ? box2d[k] > 3.499 : ours[k] > 3.499)
              << name << " ray " << k << ": " << ours[k] << " vs " << box2d[k];
          continue;
        }
        EXPECT_NEAR(ours[k], box2d[k], 1e-3) << name << " ray " << k;
        ++compared;
      }
    }
    EXPECT_GT(compared, 1000) << name;
  }
}

}  // namespace
}  // namespace lsnav::actors::sim
