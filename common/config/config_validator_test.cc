#include "common/config/config_validator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/config/experiment_config.h"

namespace lsnav::common {
namespace {

proto::ExperimentConfig PaperConfig() {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_TRUE(LoadExperimentConfig(kDefaultConfigPath, {}, &config, &error)) << error;
  return config;
}

// The single error a one-field change produces.
std::string OnlyError(const proto::ExperimentConfig& config) {
  const auto errors = ValidateExperimentConfig(config);
  EXPECT_EQ(errors.size(), 1u);
  return errors.empty() ? "" : errors.front();
}

TEST(ConfigValidator, PaperConfigIsValid) {
  EXPECT_TRUE(ValidateExperimentConfig(PaperConfig()).empty());
}

TEST(ConfigValidator, ARateLimiterWindowNarrowerThanABatchIsRejected) {
  auto config = PaperConfig();
  config.mutable_replay()->set_samples_per_insert_tolerance(1);  // 2 x 1 x 8 = 16 < 32 + 8
  EXPECT_NE(OnlyError(config).find("replay.samples_per_insert_tolerance: with replay.samples_per_insert 8 and "
                                   "learner.batch_size 32 the rate limiter deadlocks"),
            std::string::npos);
  config.mutable_replay()->set_samples_per_insert_tolerance(2.5);  // 40 >= 40: enough
  EXPECT_TRUE(ValidateExperimentConfig(config).empty());
}

TEST(ConfigValidator, OverlapMustCoverBurnIn) {
  auto config = PaperConfig();
  config.mutable_replay()->set_sequence_overlap(4);  // burn_in is 5
  EXPECT_EQ(OnlyError(config), "replay.sequence_overlap: must be >= replay.burn_in (5), got 4");
}

TEST(ConfigValidator, AnAnnealedLearningRateNeedsAPositiveFinalRateNoLargerThanTheFirst) {
  auto config = PaperConfig();
  // The shipped config anneals over its budget; these start from a constant rate.
  config.mutable_learner()->set_learning_rate_decay_budget(0);
  config.mutable_learner()->set_final_learning_rate(0);
  EXPECT_TRUE(ValidateExperimentConfig(config).empty());
  config.mutable_learner()->set_learning_rate_decay_updates(1000);
  EXPECT_EQ(OnlyError(config), "learner.final_learning_rate: must be > 0, got 0");
  config.mutable_learner()->set_final_learning_rate(2e-3);
  EXPECT_EQ(OnlyError(config), "learner.final_learning_rate: an annealed rate must not grow: 0.002 > learning_rate 0.001");
  config.mutable_learner()->set_final_learning_rate(1e-4);
  EXPECT_TRUE(ValidateExperimentConfig(config).empty());
  config.mutable_learner()->set_learning_rate_decay_budget(0.5);
  EXPECT_EQ(OnlyError(config),
            "learner.learning_rate_decay_budget: set it or learning_rate_decay_updates, not both");
  config.mutable_learner()->set_learning_rate_decay_updates(0);
  EXPECT_TRUE(ValidateExperimentConfig(config).empty());
  config.mutable_learner()->set_learning_rate_decay_budget(1.5);
  EXPECT_EQ(OnlyError(config), "learner.learning_rate_decay_budget: must be in [0, 1], got 1.5");
  config.mutable_learner()->set_learning_rate_decay_budget(std::nan(""));
  const std::vector<std::string> errors = ValidateExperimentConfig(config);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors.front(), "learner.learning_rate_decay_budget: must be finite, got nan");
  config.mutable_learner()->set_learning_rate_decay_budget(0);
  config.mutable_learner()->set_learning_rate_decay_updates(-1);
  EXPECT_EQ(OnlyError(config), "learner.learning_rate_decay_updates: must be >= 0, got -1");
}

TEST(ConfigValidator, TheLocalisableGeodesicNeedsItsThreshold) {
  auto config = PaperConfig();
  config.mutable_env()->mutable_reward()->set_shaping(proto::TRUE_LOCALISABLE_GEODESIC);
  config.mutable_env()->mutable_reward()->clear_localisable_max_std_m();
  EXPECT_EQ(OnlyError(config),
            "env.reward.localisable_max_std_m: must be > 0 with shaping TRUE_LOCALISABLE_GEODESIC, got 0");
  config.mutable_env()->mutable_reward()->set_localisable_max_std_m(0.007);
  EXPECT_TRUE(ValidateExperimentConfig(config).empty());
  config.mutable_env()->mutable_reward()->set_localisable_margin_m(-0.1);
  EXPECT_EQ(OnlyError(config), "env.reward.localisable_margin_m: must be in [0, 2], got -0.1");
  config.mutable_env()->mutable_reward()->set_localisable_margin_m(5);
  EXPECT_EQ(OnlyError(config), "env.reward.localisable_margin_m: must be in [0, 2], got 5");
  config.mutable_env()->mutable_reward()->set_localisable_margin_m(0.4);
  EXPECT_TRUE(ValidateExperimentConfig(config).empty());
}

TEST(ConfigValidator, TheShapingClearanceKeepsTheDoorsOpen) {
  auto config = PaperConfig();
  config.mutable_env()->mutable_reward()->set_shaping_clearance_m(0.5);
  EXPECT_EQ(OnlyError(config), "env.reward.shaping_clearance_m: must be in [0, 0.3], got 0.5");
  config.mutable_env()->mutable_reward()->set_shaping_clearance_m(-0.1);
  EXPECT_EQ(OnlyError(config), "env.reward.shaping_clearance_m: must be in [0, 0.3], got -0.1");
  config.mutable_env()->mutable_reward()->set_shaping_clearance_m(0.15);
  EXPECT_TRUE(ValidateExperimentConfig(config).empty());
}

TEST(ConfigValidator, TheDetourCurriculumNeedsAShapingThatKeepsOutOfPlacesAndARadius) {
  auto config = PaperConfig();
  config.mutable_actor()->set_detour_start_fraction(0.25);
  config.mutable_actor()->set_detour_start_radius_m(0);
  EXPECT_EQ(OnlyError(config), "actor.detour_start_radius_m: must be in (0, 10] with a detour_start_fraction, got 0");
  config.mutable_actor()->set_detour_start_radius_m(3);
  EXPECT_TRUE(ValidateExperimentConfig(config).empty());
  config.mutable_actor()->set_detour_start_fraction(1.5);
  EXPECT_EQ(OnlyError(config), "actor.detour_start_fraction: must be in [0, 1], got 1.5");
  config.mutable_actor()->set_detour_start_fraction(0.25);
  config.mutable_env()->mutable_reward()->set_shaping(proto::TRUE_GEODESIC);
  EXPECT_EQ(OnlyError(config),
            "actor.detour_start_fraction: needs env.reward.shaping TRUE_SAFE_GEODESIC or TRUE_LOCALISABLE_GEODESIC, "
            "got TRUE_GEODESIC");
}

TEST(ConfigValidator, TheDetourCurriculumsBoundsAreStatedTogetherInOrder) {
  auto config = PaperConfig();
  config.mutable_actor()->set_detour_start_fraction(0.25);
  config.mutable_actor()->set_detour_start_radius_m(3);
  config.mutable_actor()->clear_detour_min_extra_m();
  config.mutable_actor()->set_detour_max_extra_m(1);
  EXPECT_EQ(OnlyError(config), "actor.detour_max_extra_m: needs detour_min_extra_m set too");
  config.mutable_actor()->set_detour_min_extra_m(1);
  EXPECT_EQ(OnlyError(config), "actor.detour_max_extra_m: must exceed detour_min_extra_m (1), got 1");
  config.mutable_actor()->set_detour_min_extra_m(-1);
  EXPECT_EQ(OnlyError(config), "actor.detour_min_extra_m: must be in [0, 20], got -1");
  config.mutable_actor()->set_detour_min_extra_m(0);
  EXPECT_TRUE(ValidateExperimentConfig(config).empty());
}

TEST(ConfigValidator, TheNearWallPenaltyIsACostWithinAClearanceThatLeavesDoorsMiddlesFree) {
  auto config = PaperConfig();
  auto* reward = config.mutable_env()->mutable_reward();
  reward->set_near_wall_penalty(0.5);
  EXPECT_EQ(OnlyError(config), "env.reward.near_wall_penalty: must be <= 0, got 0.5");
  reward->set_near_wall_penalty(-1);
  EXPECT_EQ(OnlyError(config), "env.reward.near_wall_clearance_m: must be > 0 with a near_wall_penalty, got 0");
  reward->set_near_wall_clearance_m(0.6);
  EXPECT_EQ(OnlyError(config), "env.reward.near_wall_clearance_m: must be in [0, 0.45], got 0.6");
  reward->set_near_wall_clearance_m(0.15);
  EXPECT_TRUE(ValidateExperimentConfig(config).empty());
}

TEST(ConfigValidator, AnEmptyTrainingMapNameIsNamedByItsEntry) {
  auto config = PaperConfig();
  config.mutable_simulator()->clear_training_maps();  // the shipped config lists 64
  config.mutable_simulator()->add_training_maps("train");
  config.mutable_simulator()->add_training_maps("");
  EXPECT_EQ(OnlyError(config), "simulator.training_maps[1]: must name a map");
  config.mutable_simulator()->set_training_maps(1, "train");
  for (int i = 0; i < 255; ++i) config.mutable_simulator()->add_training_maps("train");
  EXPECT_EQ(OnlyError(config), "simulator.training_maps: must list at most 256 maps, got 257");
}

TEST(ConfigValidator, RejectsPositiveRLost) {
  auto config = PaperConfig();
  config.mutable_env()->mutable_reward()->set_r_lost(5);
  EXPECT_EQ(OnlyError(config), "env.reward.r_lost: must be < 0, got 5");
}

TEST(ConfigValidator, NetworkInputMustMatchBeams) {
  auto config = PaperConfig();
  config.mutable_lidar()->set_num_beams(90);
  EXPECT_EQ(OnlyError(config), "network.input_size: must equal lidar.num_beams + 2 (92), got 74");
}

TEST(ConfigValidator, BeamsMustDivideSamples) {
  auto config = PaperConfig();
  config.mutable_lidar()->set_num_beams(70);
  config.mutable_network()->set_input_size(72);
  EXPECT_EQ(OnlyError(config), "lidar.num_beams: must divide lidar.num_samples (360), got 70");
}

TEST(ConfigValidator, ActionSetMustNotBeEmpty) {
  auto config = PaperConfig();
  config.mutable_env()->mutable_actions()->clear_angular_velocities();
  const auto errors = ValidateExperimentConfig(config);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "env.actions.angular_velocities: must not be empty");
  EXPECT_EQ(errors[1],
            "network.num_actions: must equal the number of env.actions.angular_velocities (0), got 5");
}

TEST(ConfigValidator, ActionsWithinRobotLimits) {
  auto config = PaperConfig();
  config.mutable_env()->mutable_actions()->set_angular_velocities(4, 3.0);
  EXPECT_EQ(OnlyError(config),
            "env.actions.angular_velocities[4]: magnitude must be <= "
            "robot.max_angular_velocity (2.84), got 3");
  config = PaperConfig();
  config.mutable_env()->mutable_actions()->set_linear_velocity(0.3);
  EXPECT_EQ(OnlyError(config),
            "env.actions.linear_velocity: must be <= robot.max_linear_velocity (0.22), got 0.3");
}

TEST(ConfigValidator, RangesAndEnums) {
  auto config = PaperConfig();
  config.mutable_learner()->set_gamma(1.0);
  EXPECT_EQ(OnlyError(config), "learner.gamma: must be in (0, 1), got 1");

  config = PaperConfig();
  config.mutable_localisation()->set_pose_source(proto::POSE_SOURCE_UNSPECIFIED);
  EXPECT_EQ(OnlyError(config), "localisation.pose_source: must be set");

  config = PaperConfig();
  config.mutable_replay()->set_sequence_length(40);
  config.mutable_replay()->set_burn_in(40);
  const auto errors = ValidateExperimentConfig(config);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0], "replay.burn_in: must be < replay.sequence_length (40), got 40");

  config = PaperConfig();
  config.mutable_network()->set_beam_encoding(static_cast<proto::BeamEncoding>(7));  // from a damaged checkpoint
  EXPECT_EQ(OnlyError(config), "network.beam_encoding: must be one of LINEAR_RANGE, LOG_RANGE, got 7");

  config = PaperConfig();
  config.mutable_localisation()->mutable_lost_detector()->set_signal(proto::ODOMETRY_DISAGREEMENT);
  config.mutable_localisation()->mutable_lost_detector()->set_odometry_window_scans(0);
  EXPECT_EQ(OnlyError(config), "localisation.lost_detector.odometry_window_scans: must be in [1, 500], got 0");

  config = PaperConfig();  // unused without the gate, but still the size of a ring
  config.mutable_localisation()->mutable_lost_detector()->set_odometry_gate_m(0);
  config.mutable_localisation()->mutable_lost_detector()->set_odometry_window_scans(100000000);
  EXPECT_EQ(OnlyError(config),
            "localisation.lost_detector.odometry_window_scans: must be in [0, 500], got 100000000");

  config = PaperConfig();
  config.mutable_localisation()->mutable_scan_matcher()->set_p_occupied(0.4);
  EXPECT_EQ(OnlyError(config), "localisation.scan_matcher.p_occupied: must be in (0.5, 1), got 0.4");

  config = PaperConfig();
  config.mutable_transport()->set_discovery_server("nohost");
  EXPECT_EQ(OnlyError(config), "transport.discovery_server: must be host:port, got 'nohost'");

  config = PaperConfig();
  proto::SecurityOptions* security = config.mutable_transport()->mutable_security();
  security->set_identity_ca("ca.pem");
  security->set_certificate("actor.pem");
  security->set_private_key("actor.key");
  security->set_governance("governance.p7s");
  EXPECT_EQ(OnlyError(config), "transport.security.permissions: must name a file when transport.security is set");

  config = PaperConfig();
  config.mutable_transport()->add_initial_peers("10.0.0.1");
  config.mutable_transport()->set_discovery_server("10.0.0.2:11652");
  EXPECT_EQ(OnlyError(config),
            "transport.initial_peers: must be empty when transport.discovery_server is set (one way of discovery)");
}

TEST(ConfigValidator, EmptyConfigReportsEveryComponent) {
  const auto errors = ValidateExperimentConfig(proto::ExperimentConfig());
  for (const char* component : {"experiment_id", "simulator.", "robot.", "lidar.", "localisation.",
                                "env.", "network.", "replay.", "learner.", "actor.", "transport."}) {
    bool found = false;
    for (const auto& e : errors) found = found || e.rfind(component, 0) == 0;
    EXPECT_TRUE(found) << component;
  }
}

}  // namespace
}  // namespace lsnav::common
