#include "common/config/experiment_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <utility>

#include "common/config/provenance.h"
#include "tests/temp_path.h"

namespace lsnav::common {
namespace {

TEST(ExperimentConfig, LoadsPaperConfigWithPaperNumbers) {
  proto::ExperimentConfig config;
  std::string error;
  ASSERT_TRUE(LoadExperimentConfig(kDefaultConfigPath, {}, &config, &error)) << error;
  EXPECT_EQ(config.lidar().num_beams(), 72);
  EXPECT_EQ(config.lidar().num_samples(), 360);
  EXPECT_EQ(config.network().input_size(), 74);
  EXPECT_EQ(config.env().actions().linear_velocity(), 0.1);
  const std::vector<double> omegas(config.env().actions().angular_velocities().begin(),
                                   config.env().actions().angular_velocities().end());
  EXPECT_EQ(omegas, (std::vector<double>{-1.5, -0.75, 0, 0.75, 1.5}));
  EXPECT_TRUE(config.network().recurrent());
  EXPECT_EQ(config.network().dense_units_size() + 1, 3);  // + the output layer
}

TEST(ExperimentConfig, OverrideIsValidatedLikeTheFile) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_FALSE(LoadExperimentConfig(kDefaultConfigPath, {"env.reward.r_lost=5"}, &config, &error));
  EXPECT_EQ(error, "env.reward.r_lost: must be < 0, got 5");
}

TEST(ExperimentConfig, OverridesApplyInOrder) {
  proto::ExperimentConfig config;
  std::string error;
  ASSERT_TRUE(LoadExperimentConfig(kDefaultConfigPath, {"seed=3", "seed=4"}, &config, &error))
      << error;
  EXPECT_EQ(config.seed(), 4u);
}

TEST(ExperimentConfig, AFileOverItsBaseReplacesWhatItSetsEvenToADefault) {
  const std::string top = tests::TempPath("top.textproto");
  std::ofstream(top) << "base: \"configs/paper.textproto\"\n"
                        "seed: 9\n"
                        "env { lost_termination: false reward { r_lost: -50 } }\n"
                        "network { dense_units: [32] }\n";
  proto::ExperimentConfig config, paper;
  std::string error;
  ASSERT_TRUE(LoadExperimentConfig(top, {}, &config, &error)) << error;
  ASSERT_TRUE(LoadExperimentConfig(kDefaultConfigPath, {}, &paper, &error)) << error;
  EXPECT_TRUE(paper.env().lost_termination());
  EXPECT_FALSE(config.env().lost_termination());  // false is proto3's default, and still replaces true
  EXPECT_EQ(config.env().reward().r_lost(), -50);
  EXPECT_EQ(config.env().reward().r_collision(), paper.env().reward().r_collision());  // kept from the base
  EXPECT_EQ(config.network().dense_units_size(), 1);  // replaced, not appended to
  EXPECT_EQ(config.seed(), 9u);
  EXPECT_TRUE(config.base().empty());  // the effective config is complete
  EXPECT_EQ(config.lidar().num_beams(), paper.lidar().num_beams());
}

TEST(ExperimentConfig, TrainingMapsThatNameOnlyTheMapAreTheMapAlone) {
  const std::string top = tests::TempPath("one_map.textproto");
  std::ofstream(top) << "base: \"configs/paper.textproto\"\n"
                        "simulator { training_maps: [\"train\", \"train\"] }\n";
  proto::ExperimentConfig config, several;
  std::string error;
  ASSERT_TRUE(LoadExperimentConfig(top, {}, &config, &error)) << error;
  EXPECT_EQ(config.simulator().training_maps_size(), 0);
  // The same config with the list never set: one hash. `full` seed 3 recorded it when it
  // trained on `train` alone (docs/results/single_map/runs/full_s3.json).
  ASSERT_TRUE(LoadExperimentConfig("configs/experiments/single_map.textproto",
                                   {"seed=3", "transport.udp_interfaces=127.0.0.1"}, &config, &error))
      << error;
  EXPECT_EQ(ConfigHash(config), "f279140c7da91001");
  // A list with another map in it is kept, and so is the shipped one.
  ASSERT_TRUE(LoadExperimentConfig(top, {"simulator.training_maps=[\"train\", \"open_room\"]"}, &several, &error)) << error;
  EXPECT_EQ(several.simulator().training_maps_size(), 2);
  ASSERT_TRUE(LoadExperimentConfig(kDefaultConfigPath, {}, &several, &error)) << error;
  EXPECT_EQ(several.simulator().training_maps_size(), 64);
}

TEST(ExperimentConfig, DetourStartsTurnedOffLeaveNoShapeBehind) {
  const auto hash_of = [](const std::string& path, std::vector<std::string> overrides) {
    proto::ExperimentConfig config;
    std::string error;
    EXPECT_TRUE(LoadExperimentConfig(path, overrides, &config, &error)) << error;
    return std::make_pair(ConfigHash(config), config.actor());
  };
  const std::vector<std::string> run = {"seed=1", "transport.udp_interfaces=127.0.0.1"};
  // The shipped config has the curriculum; `full_n3_lstm128` turns it off over it and is
  // the config `full` seed 1 recorded before the shipped one had it
  // (docs/results/full_n3_lstm128/runs/full_s1.json).
  const auto [shipped_hash, shipped] = hash_of(kDefaultConfigPath, {});
  EXPECT_GT(shipped.detour_start_fraction(), 0);
  EXPECT_TRUE(shipped.has_detour_max_extra_m());
  const auto [off_hash, off] = hash_of("configs/experiments/full_n3_lstm128.textproto", run);
  EXPECT_EQ(off_hash, "766c39f2854c870a");
  EXPECT_EQ(off.detour_start_radius_m(), 0);
  EXPECT_FALSE(off.has_detour_min_extra_m());
  EXPECT_FALSE(off.has_detour_max_extra_m());
  // Turned on again over it (`detour_starts`, through `single_map`), the bounds start unset:
  // its seed 1 recorded this (docs/results/single_map/runs/detour_starts_s1.json).
  const auto [on_hash, on] = hash_of("configs/experiments/detour_starts.textproto", run);
  EXPECT_EQ(on_hash, "74dcab8d8ce96d6b");
  EXPECT_FALSE(on.has_detour_max_extra_m());
  // An override that turns it off drops the shape too, and one that only moves the shape
  // keeps it.
  EXPECT_FALSE(hash_of(kDefaultConfigPath, {"actor.detour_start_fraction=0"}).second.has_detour_min_extra_m());
  EXPECT_EQ(hash_of(kDefaultConfigPath, {"actor.detour_max_extra_m=2"}).second.detour_max_extra_m(), 2);
}

TEST(ExperimentConfig, EveryShippedExperimentLoadsAndIsNamedAfterItsFile) {
  int experiments = 0;
  for (const auto& entry : std::filesystem::directory_iterator("configs/experiments")) {
    proto::ExperimentConfig config;
    std::string error;
    ASSERT_TRUE(LoadExperimentConfig(entry.path().string(), {}, &config, &error)) << error;
    EXPECT_EQ(config.experiment_id(), entry.path().stem().string());
    ++experiments;
  }
  EXPECT_GE(experiments, 4);  // full, no_rlost, mlp, ground_truth
}

TEST(ExperimentConfig, ABadOrCyclicBaseIsOneClearLine) {
  const std::string missing = tests::TempPath("missing_base.textproto");
  std::ofstream(missing) << "base: \"/nonexistent/base.textproto\"\n";
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_FALSE(LoadExperimentConfig(missing, {}, &config, &error));
  EXPECT_EQ(error, "/nonexistent/base.textproto: cannot open file");
  const std::string cycle = tests::TempPath("cycle.textproto");
  std::ofstream(cycle) << "base: \"" << cycle << "\"\n";
  EXPECT_FALSE(LoadExperimentConfig(cycle, {}, &config, &error));
  EXPECT_NE(error.find("bases deep (a cycle?)"), std::string::npos) << error;
}

}  // namespace
}  // namespace lsnav::common
