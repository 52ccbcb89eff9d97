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
    : encoding_(layout.options()),
      recurrent_(layout.options().recurrent()),
      input_size_(layout.options().input_size()),
      hidden_(layout.options().lstm_hidden_size()) {
  if (recurrent_) {
    const RowMatrix w_ih = Matrix(layout, weights, "lstm.weight_ih");
    w_lstm_.resize(w_ih.rows(), input_size_ + hidden_);
    w_lstm_ << w_ih, Matrix(layout, weights, "lstm.weight_hh");
    b_lstm_ = Vector(layout, weights, "lstm.bias_ih") + Vector(layout, weights, "lstm.bias_hh");
    input_.resize(input_size_ + hidden_);
    gates_.resize(4 * hidden_);
  }
  for (int i = 0; i < layout.options().dense_units_size(); ++i) {
    const std::string prefix = "dense" + std::to_string(i);
    dense_w_.push_back(Matrix(layout, weights, (prefix + ".weight").c_str()));
    dense_b_.push_back(Vector(layout, weights, (prefix + ".bias").c_str()));
    activations_.emplace_back(dense_b_.back().size());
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
  const Eigen::VectorXf* activation = nullptr;
  if (recurrent_) {
    const int h = hidden_;
    input_.head(input_size_) = x;
    encoding_.Apply(input_.head(input_size_));
    input_.tail(h) = state->h;
    gates_.noalias() = w_lstm_ * input_;
    gates_ += b_lstm_;
    // Vectorised: sigmoid(v) = (tanh(v / 2) + 1) / 2, so every gate goes through Eigen's
    // SIMD tanh; scalar exp() calls took half of a step's time.
    auto gate = [&](int k) { return 0.5f * ((0.5f * gates_.segment(k * h, h).array()).tanh() + 1.0f); };
    state->c.array() = gate(1) * state->c.array() + gate(0) * gates_.segment(2 * h, h).array().tanh();
    state->h.array() = gate(3) * state->c.array().tanh();
    activation = &state->h;
  }
  Eigen::VectorXf input;
  if (!recurrent_) {
    input = x;
    encoding_.Apply(input);
    activation = &input;
  }
  for (size_t i = 0; i < dense_w_.size(); ++i) {
    activations_[i].noalias() = dense_w_[i] * *activation;
    activations_[i] = (activations_[i] + dense_b_[i]).cwiseMax(0.0f);
    activation = &activations_[i];
  }
  Eigen::Map<Eigen::VectorXf>(q, out_b_.size()).noalias() = out_w_ * *activation;
  Eigen::Map<Eigen::VectorXf>(q, out_b_.size()) += out_b_;
}

}  // namespace lsnav::common
