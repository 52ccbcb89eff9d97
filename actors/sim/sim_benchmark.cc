#include "actors/sim/sim_benchmark.h"

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "actors/sim/lidar.h"
#include "actors/sim/map_loader.h"
#include "actors/sim/pose_sampler.h"
#include "actors/sim/world.h"
#include "common/math/statistics.h"

namespace lsnav::actors::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Micros(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::micro>(to - from).count();
}

}  // namespace

bool RunSimBenchmark(const proto::ExperimentConfig& config, int iterations,
                     proto::SimBenchmark* result, std::string* error) {
  proto::Map map;
  if (!LoadMap(config.simulator().map(), config.robot().radius_m(), &map, error)) return false;
  const MapGeometry geometry(map);
  World world(config.simulator(), config.robot(), geometry);
  Lidar lidar(config.lidar(), geometry, config.seed());
  const PoseSampler sampler(config.env().sampler(), config.robot().radius_m(), geometry);
  std::mt19937_64 rng(config.seed());
  std::uniform_int_distribution<int> action(0, config.env().actions().angular_velocities_size() - 1);

  const int num_samples = config.lidar().num_samples();
  std::vector<float> scan, box2d_scan(num_samples);
  std::vector<double> physics, own, box2d, both;
  int since_reset = 1 << 30;
  const int warmup = iterations / 10;
  for (int i = 0; i < warmup + iterations; ++i) {
    if (world.collided() || since_reset > 300) {
      common::Pose2 start;
      Eigen::Vector2d goal;
      if (!sampler.Sample(&rng, &start, &goal)) {
        *error = "cannot sample a start pose on map " + map.name();
        return false;
      }
      world.Reset(start);
      since_reset = 0;
    }
    ++since_reset;
    if (!world.SetCommand(config.env().actions().linear_velocity(),
                          config.env().actions().angular_velocities(action(rng)), error)) {
      return false;
    }
    const auto t0 = Clock::now();
    for (int r = 0; r < config.env().action_repeat(); ++r) world.Advance();
    const auto t1 = Clock::now();
    lidar.Scan(world.pose(), &scan);
    const auto t2 = Clock::now();
    world.Box2DScan(world.pose(), num_samples, config.lidar().range_max_m(), box2d_scan.data());
    const auto t3 = Clock::now();
    if (i < warmup) continue;
    physics.push_back(Micros(t0, t1));
    own.push_back(Micros(t1, t2));
    box2d.push_back(Micros(t2, t3));
    both.push_back(Micros(t0, t2));
  }
  result->set_map(map.name());
  result->set_iterations(iterations);
  result->set_physics_step_us(common::Median(physics));
  result->set_scan_us(common::Median(own));
  result->set_box2d_scan_us(common::Median(box2d));
  result->set_step_and_scan_us(common::Median(both));
  result->set_steps_per_s(1e6 / result->step_and_scan_us());
  result->set_box2d_over_own_scan_ratio(result->box2d_scan_us() / result->scan_us());
  result->set_num_samples(num_samples);
  result->set_num_walls(static_cast<int>(geometry.segments().size()));
  return true;
}

}  // namespace lsnav::actors::sim
