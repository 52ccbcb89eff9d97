#include "learner/q_network.h"

#include <gtest/gtest.h>

#include <random>

#include "common/config/experiment_config.h"
#include "common/nn/eigen_q_network.h"

namespace lsnav::learner {
namespace {

proto::NetworkOptions Options(bool recurrent) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, {}, &config, &error)) << error;
  config.mutable_network()->set_recurrent(recurrent);
  return config.network();
}

// Max |Q_eigen - Q_torch| over a random 100-step sequence.
double MaxDifference(bool recurrent) {
  torch::manual_seed(3);
  const proto::NetworkOptions options = Options(recurrent);
  QNetwork model(options);
  const common::NetworkLayout layout(options);
  const common::EigenQNetwork eigen(layout, model->ToFlat(layout));

  const int steps = 100;
  const torch::Tensor observations = torch::rand({steps, 1, options.input_size()});
  torch::NoGradGuard no_grad;
  const auto [q_torch, unused] = model->forward(observations, model->InitialState(1));
  common::LstmState state = eigen.InitialState();
  std::vector<float> q(options.num_actions());
  double worst = 0;
  for (int t = 0; t < steps; ++t) {
    const torch::Tensor row = observations[t][0].contiguous();
    eigen.Forward(row.data_ptr<float>(), &state, q.data());
    for (int a = 0; a < options.num_actions(); ++a) {
      worst = std::max(worst, std::abs(static_cast<double>(q[a]) - q_torch[t][0][a].item<double>()));
    }
  }
  return worst;
}

TEST(QNetwork, EigenMatchesLibtorchRecurrent) { EXPECT_LE(MaxDifference(true), 1e-5); }

TEST(QNetwork, EigenMatchesLibtorchMlp) { EXPECT_LE(MaxDifference(false), 1e-5); }

TEST(QNetwork, FlatWeightsRoundTrip) {
  const proto::NetworkOptions options = Options(true);
  const common::NetworkLayout layout(options);
  torch::manual_seed(1);
  QNetwork a(options);
  torch::manual_seed(2);
  QNetwork b(options);
  const auto flat = a->ToFlat(layout);
  EXPECT_NE(flat, b->ToFlat(layout));
  b->FromFlat(layout, flat);
  EXPECT_EQ(flat, b->ToFlat(layout));
  EXPECT_EQ(layout.num_floats(), 4 * 128 * (74 + 128) + 8 * 128 + 128 * 128 + 128 + 64 * 128 + 64 + 5 * 64 + 5);
}

TEST(NetworkLayout, HashDependsOnShapes) {
  proto::NetworkOptions options = Options(true);
  const uint64_t paper = common::NetworkLayout(options).hash();
  EXPECT_EQ(paper, common::NetworkLayout(options).hash());
  options.set_lstm_hidden_size(64);
  EXPECT_NE(paper, common::NetworkLayout(options).hash());
  options = Options(false);
  EXPECT_NE(paper, common::NetworkLayout(options).hash());
}

}  // namespace
}  // namespace lsnav::learner
