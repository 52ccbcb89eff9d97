#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lsnav/proto/config.pb.h"

namespace lsnav::common {

// Where each parameter of the Q-network lives in one flat float array, so that the
// learner (libtorch) and the actors (Eigen) exchange weights without either knowing the
// other's types. Matrices are row-major [rows x cols] as libtorch stores them; the LSTM
// follows PyTorch's gate order (input, forget, cell, output).
class NetworkLayout {
 public:
  struct Block {
    std::string name;
    int rows;  // 1 for a bias
    int cols;
    int64_t offset;
    int64_t size() const { return static_cast<int64_t>(rows) * cols; }
  };

  // Bumped whenever the meaning of the flat array changes.
  static constexpr uint32_t kVersion = 1;

  explicit NetworkLayout(const proto::NetworkOptions& options);

  const std::vector<Block>& blocks() const { return blocks_; }
  // The block with this name; aborts if there is none (a programming error).
  const Block& block(const std::string& name) const;
  int64_t num_floats() const { return num_floats_; }
  // FNV-1a over the version, names, shapes and beam encoding: two layouts with the same hash interpret
  // the same flat array the same way.
  uint64_t hash() const { return hash_; }
  const proto::NetworkOptions& options() const { return options_; }

 private:
  void Add(const std::string& name, int rows, int cols);

  const proto::NetworkOptions options_;
  std::vector<Block> blocks_;
  int64_t num_floats_ = 0;
  uint64_t hash_ = 0;
};

}  // namespace lsnav::common
