#include "common/config/text_proto_file.h"

#include <gtest/gtest.h>

#include "lsnav/proto/config.pb.h"

namespace lsnav::common {
namespace {

TEST(TextProtoFile, SyntaxErrorNamesLineAndColumn) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_FALSE(MergeTextProto("seed: 1\nenv {\n  goal_tolerance 1e-3\n}\n", "x.textproto",
                              &config, &error));
  EXPECT_EQ(error.rfind("x.textproto:3:", 0), 0u) << error;
}

TEST(TextProtoFile, UnknownFieldIsNamed) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_FALSE(MergeTextProto("env { reward { r_lots: -1 } }", "y", &config, &error));
  EXPECT_NE(error.find("r_lots"), std::string::npos) << error;
  EXPECT_EQ(error.rfind("y:1:", 0), 0u) << error;
}

TEST(TextProtoFile, MissingFileIsReported) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_FALSE(ReadTextProtoFile("/nonexistent/file.textproto", &config, &error));
  EXPECT_EQ(error, "/nonexistent/file.textproto: cannot open file");
}

TEST(TextProtoFile, MergeKeepsOtherFields) {
  proto::ExperimentConfig config;
  config.set_seed(9);
  std::string error;
  ASSERT_TRUE(MergeTextProto("experiment_id: \"a\"", "z", &config, &error)) << error;
  EXPECT_EQ(config.seed(), 9u);
  EXPECT_EQ(config.experiment_id(), "a");
}

}  // namespace
}  // namespace lsnav::common
