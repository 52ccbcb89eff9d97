#include "learner/q_network.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace lsnav::learner {

QNetworkImpl::QNetworkImpl(const proto::NetworkOptions& options) : options_(options), encoding_(options) {
  int64_t width = options.input_size();
  if (options.recurrent()) {
    lstm_ = register_module("lstm", torch::nn::LSTM(torch::nn::LSTMOptions(width, options.lstm_hidden_size())));
    width = options.lstm_hidden_size();
  }
  for (int i = 0; i < options.dense_units_size(); ++i) {
    dense_.push_back(register_module("dense" + std::to_string(i), torch::nn::Linear(width, options.dense_units(i))));
    width = options.dense_units(i);
  }
  output_ = register_module("output", torch::nn::Linear(width, options.num_actions()));
}

QNetworkImpl::State QNetworkImpl::InitialState(int64_t batch) const {
  const int64_t h = options_.recurrent() ? options_.lstm_hidden_size() : 0;
  return {torch::zeros({1, batch, h}), torch::zeros({1, batch, h})};
}

std::tuple<torch::Tensor, QNetworkImpl::State> QNetworkImpl::forward(const torch::Tensor& observations,
                                                                      const State& state) {
  torch::Tensor x = EncodeBeams(observations);
  State next = state;
  if (options_.recurrent()) {
    auto [out, hc] = lstm_->forward(x, state);
    x = out;
    next = hc;
  }
  for (auto& layer : dense_) x = torch::relu(layer->forward(x));
  return {output_->forward(x), next};
}

torch::Tensor QNetworkImpl::EncodeBeams(const torch::Tensor& observations) const {
  if (encoding_.identity()) return observations;
  constexpr float kSpan = common::BeamEncoding::kLogSpan;
  const int64_t beams = encoding_.num_beams();
  const torch::Tensor logs = observations.narrow(-1, 0, beams).clamp_min(std::exp(-kSpan)).log() / kSpan + 1;
  return torch::cat({logs, observations.narrow(-1, beams, observations.size(-1) - beams)}, -1);
}

std::vector<std::pair<std::string, torch::Tensor>> QNetworkImpl::LayoutTensors() const {
  std::vector<std::pair<std::string, torch::Tensor>> tensors;
  if (options_.recurrent()) {
    tensors.emplace_back("lstm.weight_ih", lstm_->named_parameters()["weight_ih_l0"]);
    tensors.emplace_back("lstm.weight_hh", lstm_->named_parameters()["weight_hh_l0"]);
    tensors.emplace_back("lstm.bias_ih", lstm_->named_parameters()["bias_ih_l0"]);
    tensors.emplace_back("lstm.bias_hh", lstm_->named_parameters()["bias_hh_l0"]);
  }
  for (size_t i = 0; i < dense_.size(); ++i) {
    tensors.emplace_back("dense" + std::to_string(i) + ".weight", dense_[i]->weight);
    tensors.emplace_back("dense" + std::to_string(i) + ".bias", dense_[i]->bias);
  }
  tensors.emplace_back("output.weight", output_->weight);
  tensors.emplace_back("output.bias", output_->bias);
  return tensors;
}

std::vector<float> QNetworkImpl::ToFlat(const common::NetworkLayout& layout) const {
  std::vector<float> flat(layout.num_floats());
  for (const auto& [name, tensor] : LayoutTensors()) {
    const auto& block = layout.block(name);
    const torch::Tensor t = tensor.detach().to(torch::kFloat32).contiguous();
    if (t.numel() != block.size()) throw std::logic_error("layout does not match the model at " + name);
    std::memcpy(flat.data() + block.offset, t.data_ptr<float>(), block.size() * sizeof(float));
  }
  return flat;
}

void QNetworkImpl::FromFlat(const common::NetworkLayout& layout, const std::vector<float>& flat) {
  torch::NoGradGuard no_grad;
  for (auto& [name, tensor] : LayoutTensors()) {
    const auto& block = layout.block(name);
    const torch::Tensor source =
        torch::from_blob(const_cast<float*>(flat.data() + block.offset), tensor.sizes(), torch::kFloat32);
    tensor.copy_(source);
  }
}

}  // namespace lsnav::learner
