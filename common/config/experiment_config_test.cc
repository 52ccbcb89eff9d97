#include "common/config/experiment_config.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace lsnav::common
