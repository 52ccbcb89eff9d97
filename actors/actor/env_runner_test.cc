#include "actors/actor/env_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "common/config/experiment_config.h"
#include "common/nn/network_layout.h"

namespace lsnav::actors {
namespace {

// The scenario names of the episodes a runner with random weights has finished on
// `corridor` once there are at least `episodes`, with the detour curriculum at `fraction`.
std::vector<std::string> EpisodeScenarios(double fraction, int episodes) {
  proto::ExperimentConfig config;
  std::string error;
  // TRUE_SAFE_GEODESIC keeps the test's map load cheap; short episodes keep it quick.
  EXPECT_TRUE(common::LoadExperimentConfig(
      common::kDefaultConfigPath,
      {"simulator.map=corridor", "env.reward.shaping=TRUE_SAFE_GEODESIC", "env.max_steps=10", "actor.num_envs=2",
       "actor.detour_start_fraction=" + std::to_string(fraction), "actor.detour_start_radius_m=3"},
      &config, &error))
      << error;
  const auto map = env::NavMap::Load("corridor", config, &error);
  EXPECT_NE(map, nullptr) << error;
  std::vector<std::string> scenarios;
  std::vector<proto::EpisodeRecord> records;
  EnvRunner runner(config, map, {0.5, 0.5}, 0, 3, [](common::Sequence&&) {},
                   [&](const proto::EpisodeRecord& record, const proto::Trajectory&) { records.push_back(record); });
  const common::NetworkLayout layout(config.network());
  std::mt19937 rng(5);
  std::normal_distribution<float> w(0, 0.05f);
  std::vector<float> weights(layout.num_floats());
  for (float& v : weights) v = w(rng);
  runner.SetWeights(1, weights);
  while (static_cast<int>(records.size()) < episodes) EXPECT_TRUE(runner.Step());
  for (const proto::EpisodeRecord& record : records) {
    scenarios.push_back(record.scenario());
    // Every detour episode is one: its shortest way is through the UNSAFE corridor,
    // whose way round is longer.
    if (record.scenario() == EnvRunner::kDetourScenario) {
      EXPECT_GT(record.safe_path_m(), record.shortest_path_m() + 2);
    }
  }
  return scenarios;
}

int Detours(const std::vector<std::string>& scenarios) {
  return static_cast<int>(std::count(scenarios.begin(), scenarios.end(), EnvRunner::kDetourScenario));
}

TEST(EnvRunner, TheDetourCurriculumDrawsItsFractionOfEpisodes) {
  EXPECT_EQ(Detours(EpisodeScenarios(0, 40)), 0);
  const std::vector<std::string> all = EpisodeScenarios(1, 40);
  EXPECT_EQ(Detours(all), static_cast<int>(all.size()));
  const std::vector<std::string> half = EpisodeScenarios(0.5, 80);
  EXPECT_GT(Detours(half), 0.25 * half.size());
  EXPECT_LT(Detours(half), 0.75 * half.size());
}

}  // namespace
}  // namespace lsnav::actors
