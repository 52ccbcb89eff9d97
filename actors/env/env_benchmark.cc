#include "actors/env/env_benchmark.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "actors/env/baseline_policies.h"
#include "actors/env/nav_env.h"
#include "common/math/statistics.h"

namespace lsnav::actors::env {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kBlocks = 10;

// An environment driven by the goal seeker, timed a block of steps at a time.
class TimedEnv {
 public:
  TimedEnv(const proto::ExperimentConfig& config, std::shared_ptr<const NavMap> map,
           slam::LocaliserInstruments instruments)
      : env_(config, std::move(map), config.seed(), instruments),
        policy_(std::vector<double>(config.env().actions().angular_velocities().begin(),
                                    config.env().actions().angular_velocities().end())),
        observation_(env_.Reset()) {}

  // Seconds for `steps` steps, resets included.
  double Run(int steps) {
    const auto start = Clock::now();
    for (int i = 0; i < steps; ++i) {
      const auto t0 = Clock::now();
      const EnvStep& step = env_.Step(policy_.Act(observation_));
      step_us_.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      observation_ = step.observation;
      if (step.done) {
        observation_ = env_.Reset();
        ++episodes_;
      }
    }
    return std::chrono::duration<double>(Clock::now() - start).count();
  }
  const std::vector<double>& step_us() const { return step_us_; }
  int episodes() const { return episodes_; }

 private:
  NavEnv env_;
  GoalSeekerPolicy policy_;
  std::vector<float> observation_;
  std::vector<double> step_us_;
  int episodes_ = 1;
};

}  // namespace

bool RunEnvBenchmark(const proto::ExperimentConfig& config, int steps, proto::EnvBenchmark* result,
                     std::string* error) {
  const auto map = NavMap::Load(config.simulator().map(), config, error);
  if (map == nullptr) return false;
  TimedEnv configured(config, map, {});
  TimedEnv both(config, map, {true, true});
  const int block = std::max(1, steps / kBlocks);
  double seconds = 0, both_seconds = 0;
  std::vector<double> ratios;
  for (int done = 0; done < steps; done += block) {
    const int n = std::min(block, steps - done);
    const double a = configured.Run(n), b = both.Run(n);
    seconds += a;
    both_seconds += b;
    ratios.push_back(b / a);
  }
  result->set_map(map->map().name());
  result->set_steps(steps);
  result->set_action_repeat(config.env().action_repeat());
  result->set_env_steps_per_s(steps / seconds);
  result->set_scans_per_s(steps * config.env().action_repeat() / seconds);
  result->set_step_us(common::Median(configured.step_us()));
  result->set_episodes(configured.episodes());
  result->set_both_models_env_steps_per_s(steps / both_seconds);
  result->set_speedup_over_both_models(common::Median(ratios));
  result->set_block_steps(block);
  return true;
}

}  // namespace lsnav::actors::env
