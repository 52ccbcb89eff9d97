#pragma once

#include <torch/torch.h>

#include <tuple>
#include <vector>

#include "common/nn/beam_encoding.h"
#include "common/nn/network_layout.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::learner {

// The paper's Fig. 4 Q-network in libtorch: input (beams encoded) -> one LSTM cell -> ReLU
// dense layers -> one Q-value per action (network.recurrent: false drops the LSTM). Its parameters map
// one-to-one onto common::NetworkLayout, which the actors' Eigen copy reads.
class QNetworkImpl : public torch::nn::Module {
 public:
  using State = std::tuple<torch::Tensor, torch::Tensor>;  // (h, c), each [1, B, H]

  explicit QNetworkImpl(const proto::NetworkOptions& options);

  // observations [T, B, input_size], state as above (ignored without LSTM);
  // returns Q [T, B, num_actions] and the state after the last step.
  std::tuple<torch::Tensor, State> forward(const torch::Tensor& observations, const State& state);

  State InitialState(int64_t batch) const;
  std::vector<float> ToFlat(const common::NetworkLayout& layout) const;
  void FromFlat(const common::NetworkLayout& layout, const std::vector<float>& flat);

 private:
  // network.beam_encoding, as common::BeamEncoding applies it in the actors.
  torch::Tensor EncodeBeams(const torch::Tensor& observations) const;
  std::vector<std::pair<std::string, torch::Tensor>> LayoutTensors() const;

  proto::NetworkOptions options_;
  common::BeamEncoding encoding_;
  torch::nn::LSTM lstm_{nullptr};
  std::vector<torch::nn::Linear> dense_;
  torch::nn::Linear output_{nullptr};
};
TORCH_MODULE(QNetwork);

}  // namespace lsnav::learner
