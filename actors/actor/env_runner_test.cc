#include "actors/actor/env_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "common/config/experiment_config.h"
#include "common/nn/network_layout.h"

namespace lsnav::actors {
namespace {

// TRUE_SAFE_GEODESIC keeps the test's map loads cheap; short episodes keep it quick.
proto::ExperimentConfig Config(std::vector<std::string> overrides) {
  proto::ExperimentConfig config;
  std::string error;
  overrides.insert(overrides.begin(), {"simulator.map=corridor", "env.reward.shaping=TRUE_SAFE_GEODESIC",
                                       "env.max_steps=10", "actor.num_envs=2"});
  EXPECT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, overrides, &config, &error)) << error;
  return config;
}

// The records of the episodes a runner with random weights has finished once there are
// at least `episodes`.
std::vector<proto::EpisodeRecord> Episodes(const proto::ExperimentConfig& config, int episodes) {
  std::string error;
  const auto maps = env::NavMap::LoadTraining(config, &error);
  EXPECT_FALSE(maps.empty()) << error;
  std::vector<proto::EpisodeRecord> records;
  EnvRunner runner(config, maps, {0.5, 0.5}, 0, 3, [](common::Sequence&&) {},
                   [&](const proto::EpisodeRecord& record, const proto::Trajectory&) { records.push_back(record); });
  const common::NetworkLayout layout(config.network());
  std::mt19937 rng(5);
  std::normal_distribution<float> w(0, 0.05f);
  std::vector<float> weights(layout.num_floats());
  for (float& v : weights) v = w(rng);
  runner.SetWeights(1, weights);
  while (static_cast<int>(records.size()) < episodes) EXPECT_TRUE(runner.Step());
  return records;
}

// The scenario names of the episodes on `corridor` with the corridors' detour curriculum
// (the default bounds, not the shipped step aside) at `fraction`.
std::vector<std::string> EpisodeScenarios(double fraction, int episodes) {
  auto config = Config(
      {"actor.detour_start_fraction=" + std::to_string(fraction), "actor.detour_start_radius_m=3"});
  config.mutable_actor()->clear_detour_min_extra_m();
  config.mutable_actor()->clear_detour_max_extra_m();
  std::vector<std::string> scenarios;
  for (const proto::EpisodeRecord& record : Episodes(config, episodes)) {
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

// With several training maps every environment draws one per episode, so every map is
// trained on, in about equal shares, and each episode's record names its map.
TEST(EnvRunner, EpisodesSpreadOverTheTrainingMaps) {
  const auto config = Config({"simulator.training_maps=[\"open_room\", \"generated:3\", \"generated:4\"]"});
  std::map<std::string, int> by_map;
  const auto records = Episodes(config, 90);
  for (const proto::EpisodeRecord& record : records) ++by_map[record.map()];
  ASSERT_EQ(by_map.size(), 3u);
  for (const auto& [map, count] : by_map) {
    EXPECT_GT(count, records.size() / 6) << map;
    EXPECT_LT(count, records.size() / 2) << map;
  }
  EXPECT_EQ(by_map.count("generated:3"), 1u);
}

TEST(EnvRunner, ATrainingMapThatDoesNotLoadIsNamedByItsEntry) {
  const auto config = Config({"simulator.training_maps=[\"open_room\", \"no_such_map\"]"});
  std::string error;
  EXPECT_TRUE(env::NavMap::LoadTraining(config, &error).empty());
  EXPECT_EQ(error.rfind("simulator.training_maps[1]: ", 0), 0u) << error;
  EXPECT_NE(error.find("no_such_map"), std::string::npos) << error;
}

}  // namespace
}  // namespace lsnav::actors
