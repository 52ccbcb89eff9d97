#include "common/config/message_sanity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/config/experiment_config.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::common {
namespace {

TEST(MessageSanity, FindsNonFiniteNumbersAndLongStringsAnywhere) {
  proto::ExperimentConfig config;
  config.mutable_env()->mutable_reward()->set_distance_rate(HUGE_VAL);
  config.mutable_env()->mutable_actions()->add_angular_velocities(0.5);
  config.mutable_env()->mutable_actions()->add_angular_velocities(std::nan(""));
  config.mutable_transport()->set_discovery_server(std::string(30000, 'a'));
  const std::vector<std::string> problems = MalformedFields(config, kMaxConfigString);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0], "env.reward.distance_rate: must be finite, got inf");
  EXPECT_EQ(problems[1], "env.actions.angular_velocities[1]: must be finite, got nan");
  EXPECT_EQ(problems[2], "transport.discovery_server: must be at most 1024 characters, got 30000");
}

TEST(MessageSanity, AnEnumNumberItsTypeDoesNotNameIsFoundByFieldWithTheNamesItMayTake) {
  proto::ExperimentConfig config;
  config.mutable_localisation()->mutable_lost_detector()->set_signal(static_cast<proto::HealthSignal>(9));
  config.mutable_localisation()->set_covariance_model(proto::POINT_TO_LINE);
  const std::vector<std::string> problems = MalformedFields(config, kMaxConfigString);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "localisation.lost_detector.signal: must be one of HEALTH_SIGNAL_UNSPECIFIED, DET_C, WORST_STD, "
            "FILTERED_WORST_STD, ODOMETRY_DISAGREEMENT, got 9");
}

TEST(MessageSanity, AnUnnamedEnumNumberInAConfigFileIsRejectedInOneLine) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_FALSE(LoadExperimentConfig(kDefaultConfigPath, {"localisation.lost_detector.process_noise_source=7"},
                                    &config, &error));
  EXPECT_NE(error.find("localisation.lost_detector.process_noise_source: must be one of ESTIMATED_MOTION, "
                       "WHEEL_ODOMETRY, got 7"),
            std::string::npos)
      << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

TEST(MessageSanity, QuotedValuesAndJoinedProblemsStayOneShortLine) {
  EXPECT_EQ(QuotedValue("host:7400"), "'host:7400'");
  const std::string quoted = QuotedValue(std::string(2 << 20, 'x'));
  EXPECT_LT(quoted.size(), 100u);
  EXPECT_NE(quoted.find("(2097152 characters)"), std::string::npos);
  EXPECT_EQ(QuotedValue("a\nb"), "'a?b'");
  const std::string line = JoinProblems({"a", "b", "c", "d", "e", "f", "g"});
  EXPECT_EQ(line, "a; b; c; d; e; and 2 more");
}

TEST(MessageSanity, AHugeExperimentIdOrServerIsRejectedInOneShortLine) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_FALSE(LoadExperimentConfig(kDefaultConfigPath, {"experiment_id=" + std::string(2 << 20, 'x')}, &config,
                                    &error));
  EXPECT_EQ(error.find('\n'), std::string::npos);
  EXPECT_LT(error.size(), 400u) << error.substr(0, 400);
  EXPECT_NE(error.find("experiment_id"), std::string::npos);
  // The 30,000-character server once overflowed the stack inside std::regex.
  EXPECT_FALSE(LoadExperimentConfig(kDefaultConfigPath,
                                    {"transport.discovery_server=" + std::string(30000, 'a') + ":1"}, &config, &error));
  EXPECT_NE(error.find("transport.discovery_server"), std::string::npos);
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace lsnav::common
