#include "learner/policy_file.h"

#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>

#include "common/config/experiment_config.h"
#include "common/config/provenance.h"
#include "learner/trainer.h"
#include "tests/temp_path.h"

namespace lsnav::learner {
namespace {

proto::ExperimentConfig Config(const std::vector<std::string>& overrides) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, overrides, &config, &error)) << error;
  return config;
}

TEST(PolicyFile, AModelAndACheckpointGiveTheOnlineWeightsTheLayoutAndTheProvenance) {
  // An MLP of another size: the file, not the reader's config, says what the network is.
  const auto config = Config({"network.recurrent=false", "network.dense_units=[32]"});
  Trainer trainer(config, 5);
  std::string error;
  const auto model = tests::TempPath("model.pt"), checkpoint = tests::TempPath("checkpoint.pt");
  ASSERT_TRUE(trainer.SaveModel(model, &error)) << error;
  ASSERT_TRUE(trainer.Save(checkpoint, &error)) << error;
  for (const std::string& path : {model, checkpoint}) {
    PolicyFile policy;
    ASSERT_TRUE(ReadPolicyFile(path, &policy, &error)) << error;
    EXPECT_EQ(policy.weights, trainer.OnlineWeights()) << path;
    EXPECT_FALSE(policy.network.recurrent());
    EXPECT_EQ(policy.network.dense_units_size(), 1);
    EXPECT_EQ(policy.commit, common::BuildCommit());
    EXPECT_EQ(policy.config_hash, common::ConfigHash(config));
  }
}

TEST(PolicyFile, AModelIsAboutHalfAFreshCheckpointAndFitsInModels) {
  Trainer trainer(Config({}), 5);  // no update yet: the checkpoint has no Adam moments, only the target network
  std::string error;
  const auto model = tests::TempPath("model.pt"), checkpoint = tests::TempPath("checkpoint.pt");
  ASSERT_TRUE(trainer.SaveModel(model, &error)) << error;
  ASSERT_TRUE(trainer.Save(checkpoint, &error)) << error;
  EXPECT_LT(std::filesystem::file_size(model) * 2, std::filesystem::file_size(checkpoint) * 1.05);
  EXPECT_LT(std::filesystem::file_size(model), 3u << 20);  // what models/ may ship
}

TEST(PolicyFile, AnythingElseIsOneLineNamingTheFile) {
  const auto garbage = tests::TempPath("garbage.pt");
  std::ofstream(garbage) << "not a checkpoint";
  std::string error;
  PolicyFile policy;
  EXPECT_FALSE(ReadPolicyFile(garbage, &policy, &error));
  EXPECT_EQ(error.rfind(garbage + ": not a readable lsnav checkpoint (", 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  EXPECT_FALSE(ReadPolicyFile(tests::TempPath("missing.pt"), &policy, &error));
  EXPECT_EQ(error.rfind(tests::TempPath("missing.pt") + ": ", 0), 0u) << error;

  // A file whose config names an absurd network is refused before anything is allocated.
  {
    torch::serialize::OutputArchive archive;
    proto::ExperimentConfig huge = Config({});
    huge.mutable_network()->set_lstm_hidden_size(1 << 30);
    std::string text;
    google::protobuf::TextFormat::PrintToString(huge, &text);
    archive.write("config", c10::IValue(text));
    archive.write("layout_hash", torch::tensor(static_cast<int64_t>(0)));
    const auto path = tests::TempPath("huge.pt");
    archive.save_to(path);
    EXPECT_FALSE(ReadPolicyFile(path, &policy, &error));
    EXPECT_EQ(error.rfind(path + ": not a readable lsnav checkpoint (its config: network.lstm_hidden_size", 0), 0u)
        << error;
  }

  Trainer trainer(Config({}), 1);
  const auto cut = tests::TempPath("cut.pt");
  ASSERT_TRUE(trainer.SaveModel(cut, &error)) << error;
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) / 2);
  EXPECT_FALSE(ReadPolicyFile(cut, &policy, &error));
  EXPECT_EQ(error.rfind(cut + ": not a readable lsnav checkpoint (", 0), 0u) << error;
}

}  // namespace
}  // namespace lsnav::learner
