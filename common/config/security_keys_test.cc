#include "common/config/security_keys.h"

#include <gtest/gtest.h>

#include "common/config/config_override.h"

namespace lsnav::common {
namespace {

TEST(SecurityKeys, NamesTheRolesFilesAndRoundTripsThroughOverrides) {
  const proto::SecurityOptions actor = SecurityKeys("/k", "actor");
  EXPECT_EQ(actor.identity_ca(), "/k/ca.pem");
  EXPECT_EQ(actor.certificate(), "/k/actor.pem");
  EXPECT_EQ(actor.private_key(), "/k/actor.key");
  EXPECT_EQ(actor.governance(), "/k/governance.p7s");
  EXPECT_EQ(actor.permissions(), "/k/permissions.p7s");

  const std::vector<std::string> flags = SecurityOverrides(SecurityKeys("/k", "learner"));
  ASSERT_EQ(flags.size(), 10u);
  proto::ExperimentConfig config;
  for (size_t i = 0; i < flags.size(); i += 2) {
    ASSERT_EQ(flags[i], "--set");
    std::string error;
    ASSERT_TRUE(ApplyOverride(flags[i + 1], &config, &error)) << error;
  }
  EXPECT_EQ(config.transport().security().certificate(), "/k/learner.pem");
  EXPECT_EQ(config.transport().security().private_key(), "/k/learner.key");
  EXPECT_EQ(config.transport().security().permissions(), "/k/permissions.p7s");
}

}  // namespace
}  // namespace lsnav::common
