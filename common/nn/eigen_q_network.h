#pragma once

#include <Eigen/Core>

#include <vector>

#include "common/nn/beam_encoding.h"
#include "common/nn/network_layout.h"

namespace lsnav::common {

// The recurrent state carried between steps (empty vectors for an MLP).
struct LstmState {
  Eigen::VectorXf h;
  Eigen::VectorXf c;
};

// Q-values from a flat weight array with Eigen only, for the actors, which never link
// libtorch. Computes exactly what the learner's libtorch model does: LSTM, ReLU dense
// layers, linear output, after the same fixed beam encoding. Not thread-safe, const or not: Forward() reuses scratch buffers
// so that it allocates nothing, so each thread needs a network of its own.
class EigenQNetwork {
 public:
  EigenQNetwork(const NetworkLayout& layout, const std::vector<float>& weights);

  // A zero state, as every episode starts with.
  LstmState InitialState() const;
  // One step: reads `observation` (input_size floats), advances `state`, writes
  // num_actions Q-values to `q`.
  void Forward(const float* observation, LstmState* state, float* q) const;

 private:
  using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMatrix Matrix(const NetworkLayout& layout, const std::vector<float>& w, const char* name) const;
  Eigen::VectorXf Vector(const NetworkLayout& layout, const std::vector<float>& w, const char* name) const;

  BeamEncoding encoding_;
  bool recurrent_;
  int input_size_;
  int hidden_;
  RowMatrix w_lstm_;        // [weight_ih | weight_hh]: one product with [x; h]
  Eigen::VectorXf b_lstm_;  // bias_ih + bias_hh
  std::vector<RowMatrix> dense_w_;
  std::vector<Eigen::VectorXf> dense_b_;
  RowMatrix out_w_;
  Eigen::VectorXf out_b_;
  // Scratch, so that Forward() allocates nothing.
  mutable Eigen::VectorXf input_, gates_;
  mutable std::vector<Eigen::VectorXf> activations_;
};

}  // namespace lsnav::common
