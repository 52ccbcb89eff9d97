#include "actors/env/rollout.h"

#include <algorithm>

#include "actors/env/nav_env.h"
#include "common/math/statistics.h"

namespace lsnav::actors::env {

namespace {

void SetInterval(int hits, int trials, proto::Interval* interval) {
  const common::RateInterval ci = common::WilsonInterval(hits, trials);
  interval->set_low(ci.low);
  interval->set_high(ci.high);
}

}  // namespace

proto::RolloutSummary Summarise(const std::vector<proto::EpisodeRecord>& episodes) {
  proto::RolloutSummary s;
  s.set_episodes(static_cast<int>(episodes.size()));
  if (episodes.empty()) return s;
  int counts[6] = {0, 0, 0, 0, 0, 0};
  int unsafe = 0;
  int within_reach = 0, won_within_reach = 0, won_beyond_reach = 0;
  double spl = 0, steps = 0, path = 0;
  std::vector<double> reaches;  // of the episodes that entered an UNSAFE region
  for (const proto::EpisodeRecord& e : episodes) {
    ++counts[e.outcome()];
    const bool won = e.outcome() == proto::SUCCESS;
    within_reach += e.safe_path_within_reach() ? 1 : 0;
    (e.safe_path_within_reach() ? won_within_reach : won_beyond_reach) += won ? 1 : 0;
    spl += e.spl();
    steps += e.steps();
    path += e.path_length_m();
    unsafe += e.entered_unsafe() ? 1 : 0;
    if (e.entered_unsafe()) reaches.push_back(e.unsafe_reach_m());
  }
  const int n = static_cast<int>(episodes.size());
  const int failures = counts[proto::LOST] + counts[proto::FALSE_ARRIVAL];
  proto::OutcomeRates* rates = s.mutable_rates();
  rates->set_success(counts[proto::SUCCESS] / static_cast<double>(n));
  rates->set_collision(counts[proto::COLLISION] / static_cast<double>(n));
  rates->set_lost(counts[proto::LOST] / static_cast<double>(n));
  rates->set_false_arrival(counts[proto::FALSE_ARRIVAL] / static_cast<double>(n));
  rates->set_timeout(counts[proto::TIMEOUT] / static_cast<double>(n));
  s.set_localisation_failure_rate(failures / static_cast<double>(n));
  s.set_spl(spl / n);
  s.set_mean_steps(steps / n);
  s.set_mean_path_length_m(path / n);
  s.set_unsafe_entry_rate(unsafe / static_cast<double>(n));
  if (!reaches.empty()) {
    s.set_median_unsafe_reach_m(common::Median(reaches));
    s.set_max_unsafe_reach_m(*std::max_element(reaches.begin(), reaches.end()));
  }
  s.set_safe_path_within_reach_rate(within_reach / static_cast<double>(n));
  s.set_success_within_reach(within_reach > 0 ? won_within_reach / static_cast<double>(within_reach) : 0.0);
  s.set_success_beyond_reach(within_reach < n ? won_beyond_reach / static_cast<double>(n - within_reach) : 0.0);
  proto::OutcomeIntervals* ci = s.mutable_ci95();
  SetInterval(counts[proto::SUCCESS], n, ci->mutable_success());
  SetInterval(counts[proto::COLLISION], n, ci->mutable_collision());
  SetInterval(counts[proto::LOST], n, ci->mutable_lost());
  SetInterval(counts[proto::FALSE_ARRIVAL], n, ci->mutable_false_arrival());
  SetInterval(counts[proto::TIMEOUT], n, ci->mutable_timeout());
  SetInterval(failures, n, ci->mutable_localisation_failure());
  SetInterval(unsafe, n, ci->mutable_unsafe_entry());
  return s;
}

proto::RolloutSummary SummariseByScenario(const std::vector<const proto::Scenario*>& scenarios,
                                          const std::vector<proto::EpisodeRecord>& episodes) {
  proto::RolloutSummary s = Summarise(episodes);
  for (const proto::Scenario* scenario : scenarios) {
    std::vector<proto::EpisodeRecord> mine;
    for (const proto::EpisodeRecord& e : episodes) {
      if (e.scenario() == scenario->name()) mine.push_back(e);
    }
    proto::ScenarioSummary* row = s.add_scenarios();
    row->set_scenario(scenario->name());
    *row->mutable_summary() = Summarise(mine);
  }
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
  result->summary = options.scenario == "all" ? SummariseByScenario(scenarios, result->episodes)
                                              : Summarise(result->episodes);
  return true;
}

}  // namespace lsnav::actors::env
