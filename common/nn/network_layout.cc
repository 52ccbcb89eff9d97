#include "common/nn/network_layout.h"

#include <cstdlib>

namespace lsnav::common {
namespace {

uint64_t Fnv1a(uint64_t hash, const void* data, size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 0x100000001b3ULL;
  return hash;
}

}  // namespace

NetworkLayout::NetworkLayout(const proto::NetworkOptions& options) : options_(options) {
  int width = options.input_size();
  if (options.recurrent()) {
    const int h = options.lstm_hidden_size();
    Add("lstm.weight_ih", 4 * h, width);
    Add("lstm.weight_hh", 4 * h, h);
    Add("lstm.bias_ih", 1, 4 * h);
    Add("lstm.bias_hh", 1, 4 * h);
    width = h;
  }
  for (int i = 0; i < options.dense_units_size(); ++i) {
    Add("dense" + std::to_string(i) + ".weight", options.dense_units(i), width);
    Add("dense" + std::to_string(i) + ".bias", 1, options.dense_units(i));
    width = options.dense_units(i);
  }
  Add("output.weight", options.num_actions(), width);
  Add("output.bias", 1, options.num_actions());

  hash_ = Fnv1a(0xcbf29ce484222325ULL, &kVersion, sizeof(kVersion));
  for (const Block& b : blocks_) {
    hash_ = Fnv1a(hash_, b.name.data(), b.name.size());
    hash_ = Fnv1a(hash_, &b.rows, sizeof(b.rows));
    hash_ = Fnv1a(hash_, &b.cols, sizeof(b.cols));
  }
  // The encoding changes what the weights mean, not their shapes; mixed in only when it is
  // not the paper's, so that every checkpoint made before it existed keeps its hash.
  if (options.beam_encoding() != proto::LINEAR_RANGE) {
    const int32_t encoding = options.beam_encoding();
    hash_ = Fnv1a(hash_, &encoding, sizeof(encoding));
  }
}

void NetworkLayout::Add(const std::string& name, int rows, int cols) {
  blocks_.push_back({name, rows, cols, num_floats_});
  num_floats_ += static_cast<int64_t>(rows) * cols;
}

const NetworkLayout::Block& NetworkLayout::block(const std::string& name) const {
  for (const Block& b : blocks_) {
    if (b.name == name) return b;
  }
  std::abort();
}

}  // namespace lsnav::common
