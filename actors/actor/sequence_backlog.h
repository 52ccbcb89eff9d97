#pragma once

#include <cstdint>
#include <deque>

#include "common/rl/sequence.h"

namespace lsnav::actors {

// Sequences an actor has made but not yet published, oldest first. Bounded: past
// `capacity` the oldest is dropped (and counted), so an actor cut off from its learner
// keeps acting in bounded memory and, when the learner returns, sends its newest
// experience rather than its stalest.
class SequenceBacklog {
 public:
  explicit SequenceBacklog(int capacity) : capacity_(capacity) {}
  void Push(common::Sequence&& sequence);
  common::Sequence& front() { return queue_.front(); }
  void PopFront() { queue_.pop_front(); }
  bool empty() const { return queue_.empty(); }
  int64_t size() const { return static_cast<int64_t>(queue_.size()); }
  int64_t dropped() const { return dropped_; }

 private:
  int capacity_;
  std::deque<common::Sequence> queue_;
  int64_t dropped_ = 0;
};

}  // namespace lsnav::actors
