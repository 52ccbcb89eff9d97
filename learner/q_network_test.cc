#include "learner/q_network.h"

#include <gtest/gtest.h>

#include <random>

#include "common/config/experiment_config.h"
#include "common/nn/eigen_q_network.h"

namespace lsnav::learner {
namespace {

proto::NetworkOptions Options(bool recurrent, proto::BeamEncoding encoding = proto::LINEAR_RANGE) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, {}, &config, &error)) << error;
  config.mutable_network()->set_recurrent(recurrent);
  config.mutable_network()->set_beam_encoding(encoding);
  return config.network();
}

// Max |Q_eigen - Q_torch| over a random 100-step sequence.
double MaxDifference(bool recurrent, proto::BeamEncoding encoding = proto::LINEAR_RANGE) {
  torch::manual_seed(3);
  const proto::NetworkOptions options = Options(recurrent, encoding);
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

TEST(QNetwork, EigenMatchesLibtorchWithLogRanges) {
  EXPECT_LE(MaxDifference(true, proto::LOG_RANGE), 1e-5);
  EXPECT_LE(MaxDifference(false, proto::LOG_RANGE), 1e-5);
}

TEST(QNetwork, TheBeamEncodingChangesWhatTheSameWeightsCompute) {
  const proto::NetworkOptions linear = Options(true), log = Options(true, proto::LOG_RANGE);
  torch::manual_seed(4);
  QNetwork a(linear);
  QNetwork b(log);
  b->FromFlat(common::NetworkLayout(log), a->ToFlat(common::NetworkLayout(linear)));
  torch::NoGradGuard no_grad;
  torch::Tensor observations = torch::rand({10, 2, linear.input_size()});
  const auto [qa, sa] = a->forward(observations, a->InitialState(2));
  const auto [qb, sb] = b->forward(observations, b->InitialState(2));
  EXPECT_GT((qa - qb).abs().max().item<float>(), 1e-3);
  // Only the beams are encoded: with every beam at the maximum range both read 1.
  observations.narrow(-1, 0, linear.input_size() - 2).fill_(1.0f);
  const auto [qa1, sa1] = a->forward(observations, a->InitialState(2));
  const auto [qb1, sb1] = b->forward(observations, b->InitialState(2));
  EXPECT_LE((qa1 - qb1).abs().max().item<float>(), 1e-6);
}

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
  const int h = options.lstm_hidden_size();
  EXPECT_EQ(layout.num_floats(), 4 * h * (74 + h) + 8 * h + 128 * h + 128 + 64 * 128 + 64 + 5 * 64 + 5);
}

TEST(NetworkLayout, HashDependsOnShapesAndBeamEncoding) {
  proto::NetworkOptions options = Options(true);
  const uint64_t paper = common::NetworkLayout(options).hash();
  EXPECT_EQ(paper, common::NetworkLayout(options).hash());
  options.set_lstm_hidden_size(2 * options.lstm_hidden_size());
  EXPECT_NE(paper, common::NetworkLayout(options).hash());
  options = Options(false);
  EXPECT_NE(paper, common::NetworkLayout(options).hash());
  // The same shapes read with another encoding are another network; the paper's
  // encoding leaves the hash of every older checkpoint as it was.
  EXPECT_NE(paper, common::NetworkLayout(Options(true, proto::LOG_RANGE)).hash());
  EXPECT_EQ(paper, common::NetworkLayout(Options(true, proto::LINEAR_RANGE)).hash());
}

}  // namespace
}  // namespace lsnav::learner
