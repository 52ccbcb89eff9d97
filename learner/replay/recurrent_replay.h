#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <random>
#include <vector>

#include "common/rl/sequence.h"
#include "learner/replay/rate_limiter.h"
#include "learner/replay/sum_tree.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::learner {

struct SampledSequence {
  int64_t key;        // identifies the slot's content, for UpdatePriorities
  double weight;      // importance weight, normalised by the batch maximum
  common::Sequence sequence;
};

// The R2D2 replay, composed the way Reverb composes a table: a FIFO table of
// sequences (capacity from config; the oldest is evicted first), a prioritised selector
// (sum tree over priority^alpha, importance weights (N p)^-beta), and a rate limiter
// that holds the sample/insert ratio inside its bounds.
//
// Thread-safe: any number of threads may Insert, Sample and UpdatePriorities. Insert
// and Sample block while the rate limiter says no, up to the timeout; they return false
// if it passes (or after Close()), which callers treat as "try again" or "stop".
class RecurrentReplay {
 public:
  explicit RecurrentReplay(const proto::ReplayOptions& options, uint64_t seed = 1);

  bool Insert(common::Sequence sequence, std::chrono::milliseconds timeout);
  // Waits up to `timeout` until an Insert would not wait; false on timeout or after Close().
  bool WaitForInsertRoom(std::chrono::milliseconds timeout);
  bool Sample(int count, std::chrono::milliseconds timeout, std::vector<SampledSequence>* batch);
  // priority = eta * max|delta| + (1 - eta) * mean|delta| per sampled sequence, computed
  // by the trainer; stale keys (already evicted) are ignored.
  void UpdatePriorities(const std::vector<int64_t>& keys, const std::vector<double>& priorities);
  // Wakes all waiters; later calls fail at once.
  void Close();

  int64_t size() const;
  int64_t inserts() const;
  int64_t samples() const;
  // The priority a sequence sent without one enters at (replay.new_priority_decay).
  double new_sequence_priority() const;
  // Sum of the sequences' float and byte payloads, for the bounded-memory claim.
  int64_t payload_bytes() const;

 private:
  struct Slot {
    int64_t key = -1;
    common::Sequence sequence;
  };

  const proto::ReplayOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable can_insert_, can_sample_;
  std::vector<Slot> slots_;
  SumTree tree_;
  RateLimiter limiter_;
  std::mt19937_64 rng_;
  int64_t next_key_ = 0;
  int64_t size_ = 0;
  double max_priority_ = 1.0;
  bool closed_ = false;
};

}  // namespace lsnav::learner
