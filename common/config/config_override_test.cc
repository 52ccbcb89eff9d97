#include "common/config/config_override.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "lsnav/proto/config.pb.h"

namespace lsnav::common {
namespace {

// The one-line error of an override that must be refused.
std::string OverrideError(const std::string& override_arg) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_FALSE(ApplyOverride(override_arg, &config, &error)) << override_arg;
  return error;
}

TEST(ConfigOverride, SetsNestedScalarAndKeepsSiblings) {
  proto::ExperimentConfig config;
  config.mutable_env()->mutable_reward()->set_r_goal(100);
  std::string error;
  ASSERT_TRUE(ApplyOverride("env.reward.r_lost=-7.5", &config, &error)) << error;
  EXPECT_EQ(config.env().reward().r_lost(), -7.5);
  EXPECT_EQ(config.env().reward().r_goal(), 100);
}

TEST(ConfigOverride, ReplacesRepeatedField) {
  proto::ExperimentConfig config;
  config.mutable_env()->mutable_actions()->add_angular_velocities(9);
  std::string error;
  ASSERT_TRUE(ApplyOverride("env.actions.angular_velocities=[-1, 1]", &config, &error)) << error;
  ASSERT_EQ(config.env().actions().angular_velocities_size(), 2);
  EXPECT_EQ(config.env().actions().angular_velocities(0), -1);
}

TEST(ConfigOverride, StringsAndEnumsNeedNoQuotes) {
  proto::ExperimentConfig config;
  std::string error;
  ASSERT_TRUE(ApplyOverride("simulator.map=corridor", &config, &error)) << error;
  ASSERT_TRUE(ApplyOverride("localisation.pose_source=GROUND_TRUTH", &config, &error)) << error;
  EXPECT_EQ(config.simulator().map(), "corridor");
  EXPECT_EQ(config.localisation().pose_source(), proto::GROUND_TRUTH);
}

TEST(ConfigOverride, ARepeatedStringTakesOneBareValueOrAList) {
  proto::ExperimentConfig config;
  std::string error;
  ASSERT_TRUE(ApplyOverride("transport.udp_interfaces=127.0.0.1", &config, &error)) << error;
  ASSERT_EQ(config.transport().udp_interfaces_size(), 1);
  EXPECT_EQ(config.transport().udp_interfaces(0), "127.0.0.1");
  ASSERT_TRUE(ApplyOverride("transport.udp_interfaces=[\"10.0.0.1\", \"10.0.0.2\"]", &config, &error)) << error;
  ASSERT_EQ(config.transport().udp_interfaces_size(), 2);
  EXPECT_EQ(config.transport().udp_interfaces(1), "10.0.0.2");
}

TEST(ConfigOverride, UnknownFieldIsNamed) {
  EXPECT_EQ(OverrideError("env.rewards.r_lost=1"), "--set env.rewards.r_lost=1: env.rewards: no such field in lsnav.proto.EnvOptions");
}

TEST(ConfigOverride, BadValueIsReported) {
  EXPECT_THAT(OverrideError("env.reward.r_lost=lots"), ::testing::HasSubstr("bad value 'lots' for env.reward.r_lost"));
}

TEST(ConfigOverride, MissingEqualsIsReported) {
  EXPECT_EQ(OverrideError("env.reward.r_lost"), "--set env.reward.r_lost: expected field.path=value");
}

TEST(ConfigOverride, CannotDescendIntoScalar) {
  EXPECT_THAT(OverrideError("seed.x=1"), ::testing::HasSubstr("seed is not a message"));
}

}  // namespace
}  // namespace lsnav::common
