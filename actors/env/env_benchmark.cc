#include "actors/env/env_benchmark.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "actors/env/baseline_policies.h"
#include "actors/env/nav_env.h"
#include "common/math/statistics.h"

namespace lsnav::actors::env {

bool RunEnvBenchmark(const proto::ExperimentConfig& config, int steps, proto::EnvBenchmark* result,
                     std::string* error) {
  const auto map = NavMap::Load(config.simulator().map(), config, error);
  if (map == nullptr) return false;
  NavEnv env(config, map, config.seed());
  const std::vector<double> omegas(config.env().actions().angular_velocities().begin(),
                                   config.env().actions().angular_velocities().end());
  GoalSeekerPolicy policy(omegas);
  using Clock = std::chrono::steady_clock;
  std::vector<double> step_us;
  step_us.reserve(steps);
  int episodes = 1;
  std::vector<float> observation = env.Reset();
  const auto start = Clock::now();
  for (int i = 0; i < steps; ++i) {
    const auto t0 = Clock::now();
    const EnvStep& step = env.Step(policy.Act(observation));
    step_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    observation = step.observation;
    if (step.done) {
      observation = env.Reset();
      ++episodes;
    }
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  result->set_map(map->map().name());
  result->set_steps(steps);
  result->set_action_repeat(config.env().action_repeat());
  result->set_env_steps_per_s(steps / seconds);
  result->set_scans_per_s(steps * config.env().action_repeat() / seconds);
  result->set_step_us(common::Median(step_us));
  result->set_episodes(episodes);
  return true;
}

}  // namespace lsnav::actors::env
