#pragma once

#include <algorithm>
#include <cstddef>
#include <deque>

#include "lsnav/proto/episode.pb.h"

namespace lsnav::learner {

// The outcomes of the last `size` episodes: the moving rates a run is judged by.
class OutcomeWindow {
 public:
  explicit OutcomeWindow(size_t size = 100) : size_(size) {}
  void Add(proto::Outcome outcome) {
    window_.push_back(outcome);
    if (window_.size() > size_) window_.pop_front();
  }
  double Rate(proto::Outcome outcome) const {
    if (window_.empty()) return 0;
    return static_cast<double>(std::count(window_.begin(), window_.end(), outcome)) / window_.size();
  }
  bool Full() const { return window_.size() >= size_; }

 private:
  size_t size_;
  std::deque<proto::Outcome> window_;
};

}  // namespace lsnav::learner
