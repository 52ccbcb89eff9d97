#include "actors/env/rollout.h"

#include "actors/env/nav_env.h"

namespace lsnav::actors::env {

proto::RolloutSummary Summarise(const std::vector<proto::EpisodeRecord>& episodes) {
  proto::RolloutSummary s;
  s.set_episodes(static_cast<int>(episodes.size()));
  if (episodes.empty()) return s;
  int counts[6] = {0, 0, 0, 0, 0, 0};
  double spl = 0, steps = 0, unsafe = 0;
  for (const proto::EpisodeRecord& e : episodes) {
    ++counts[e.outcome()];
    spl += e.spl();
    steps += e.steps();
    unsafe += e.entered_unsafe() ? 1 : 0;
  }
  const double n = static_cast<double>(episodes.size());
  proto::OutcomeRates* rates = s.mutable_rates();
  rates->set_success(counts[proto::SUCCESS] / n);
  rates->set_collision(counts[proto::COLLISION] / n);
  rates->set_lost(counts[proto::LOST] / n);
  rates->set_false_arrival(counts[proto::FALSE_ARRIVAL] / n);
  rates->set_timeout(counts[proto::TIMEOUT] / n);
  s.set_spl(spl / n);
  s.set_mean_steps(steps / n);
  s.set_unsafe_entry_rate(unsafe / n);
  return s;
}

bool RunRollouts(const proto::ExperimentConfig& config, std::shared_ptr<const NavMap> map, Policy* policy,
                 const RolloutOptions& options, RolloutResult* result, std::string* error) {
  std::vector<const proto::Scenario*> scenarios;
  if (options.scenario == "all") {
    for (const proto::Scenario& s : map->map().scenarios()) scenarios.push_back(&s);
    if (scenarios.empty()) {
      *error = "--scenario all: map '" + map->map().name() + "' has no scenarios";
      return false;
    }
  } else if (!options.scenario.empty()) {
    const proto::Scenario* s = map->FindScenario(options.scenario);
    if (s == nullptr) {
      *error = "--scenario: map '" + map->map().name() + "' has no scenario '" + options.scenario + "'";
      return false;
    }
    scenarios.push_back(s);
  }
  NavEnv env(config, map, options.seed);
  for (int episode = 0; episode < options.episodes; ++episode) {
    std::vector<float> observation;
    if (scenarios.empty()) {
      observation = env.Reset();
    } else {
      const proto::Scenario& s = *scenarios[episode % scenarios.size()];
      observation = env.ResetTo({s.start().x(), s.start().y(), s.start().theta()}, {s.goal().x(), s.goal().y()},
                                s.name());
    }
    policy->Reset();
    for (bool done = false; !done;) {
      const EnvStep& step = env.Step(policy->Act(observation));
      observation = step.observation;
      done = step.done;
    }
    result->episodes.push_back(env.record());
    result->episodes.back().set_seed(options.seed);
    result->trajectories.push_back(env.trajectory());
  }
  result->summary = Summarise(result->episodes);
  return true;
}

}  // namespace lsnav::actors::env
