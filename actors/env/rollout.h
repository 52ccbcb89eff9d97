#pragma once

#include <memory>
#include <string>
#include <vector>

#include "actors/env/nav_map.h"
#include "actors/env/policy.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::actors::env {

struct RolloutOptions {
  // "" for random starts and goals, a scenario name, or "all" to cycle the map's scenarios.
  std::string scenario;
  int episodes = 100;
  uint64_t seed = 1;
};

struct RolloutResult {
  proto::RolloutSummary summary;
  std::vector<proto::EpisodeRecord> episodes;
  std::vector<proto::Trajectory> trajectories;
};

// Runs `policy` for a number of episodes on one environment and summarises the outcomes.
// Returns false with `error` if the scenario is unknown.
bool RunRollouts(const proto::ExperimentConfig& config, std::shared_ptr<const NavMap> map, Policy* policy,
                 const RolloutOptions& options, RolloutResult* result, std::string* error);

// Outcome rates with their Wilson 95% intervals, mean SPL, steps and path length, and
// the unsafe-entry rate of a set of episodes.
proto::RolloutSummary Summarise(const std::vector<proto::EpisodeRecord>& episodes);

// Summarise, plus one row per scenario (episodes matched by their record's scenario).
proto::RolloutSummary SummariseByScenario(const std::vector<const proto::Scenario*>& scenarios,
                                          const std::vector<proto::EpisodeRecord>& episodes);

}  // namespace lsnav::actors::env
