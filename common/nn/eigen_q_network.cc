#include "common/nn/eigen_q_network.h"

#include <cmath>
#include <string>

namespace lsnav::common {

EigenQNetwork::RowMatrix EigenQNetwork::Matrix(const NetworkLayout& layout, const std::vector<float>& w,
                                               const char* name) const {
  const auto& b = layout.block(name);
  return Eigen::Map<const RowMatrix>(w.data() + b.offset, b.rows, b.cols);
}

Eigen::VectorXf EigenQNetwork::Vector(const NetworkLayout& layout, const std::vector<float>& w,
                                      const char* name) const {
  const auto& b = layout.block(name);
  return Eigen::Map<const Eigen::VectorXf>(w.data() + b.offset, b.size());
}

EigenQNetwork::EigenQNetwork(const NetworkLayout& layout, const std::vector<float>& weights)
    : recurrent_(layout.options().recurrent()),
      input_size_(layout.options().input_size()),
      hidden_(layout.options().lstm_hidden_size()) {
  if (recurrent_) {
    w_ih_ = Matrix(layout, weights, "lstm.weight_ih");
    w_hh_ = Matrix(layout, weights, "lstm.weight_hh");
    b_lstm_ = Vector(layout, weights, "lstm.bias_ih") + Vector(layout, weights, "lstm.bias_hh");
  }
  for (int i = 0; i < layout.options().dense_units_size(); ++i) {
    const std::string prefix = "dense" + std::to_string(i);
    dense_w_.push_back(Matrix(layout, weights, (prefix + ".weight").c_str()));
    dense_b_.push_back(Vector(layout, weights, (prefix + ".bias").c_str()));
  }
  out_w_ = Matrix(layout, weights, "output.weight");
  out_b_ = Vector(layout, weights, "output.bias");
}

LstmState EigenQNetwork::InitialState() const {
  if (!recurrent_) return {};
  return {Eigen::VectorXf::Zero(hidden_), Eigen::VectorXf::Zero(hidden_)};
}

void EigenQNetwork::Forward(const float* observation, LstmState* state, float* q) const {
  const Eigen::Map<const Eigen::VectorXf> x(observation, input_size_);
  if (recurrent_) {
    gates_.noalias() = w_ih_ * x;
    gates_.noalias() += w_hh_ * state->h;
    gates_ += b_lstm_;
    const int h = hidden_;
    auto sigmoid = [](float v) { return 1.0f / (1.0f + std::exp(-v)); };
    for (int k = 0; k < h; ++k) {
      const float i = sigmoid(gates_[k]), f = sigmoid(gates_[h + k]);
      const float g = std::tanh(gates_[2 * h + k]), o = sigmoid(gates_[3 * h + k]);
      state->c[k] = f * state->c[k] + i * g;
      state->h[k] = o * std::tanh(state->c[k]);
    }
    activation_ = state->h;
  } else {
    activation_ = x;
  }
  for (size_t i = 0; i < dense_w_.size(); ++i) {
    Eigen::VectorXf next = dense_w_[i] * activation_ + dense_b_[i];
    activation_ = next.cwiseMax(0.0f);
  }
  Eigen::Map<Eigen::VectorXf>(q, out_b_.size()) = out_w_ * activation_ + out_b_;
}

}  // namespace lsnav::common
