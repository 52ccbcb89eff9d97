#pragma once

#include <deque>
#include <functional>
#include <vector>

#include "common/rl/sequence.h"

namespace lsnav::common {

// Cuts one environment's stream of steps into overlapping fixed-length sequences, as in
// R2D2: a new sequence starts every length - overlap steps, carries the recurrent state
// from before its first step, and never crosses an episode's end (the last one of an
// episode is padded). Not thread-safe; one per environment.
class SequenceBuilder {
 public:
  using Emit = std::function<void(Sequence&&)>;

  SequenceBuilder(int length, int overlap, int observation_size, Emit emit);

  // Starts an episode: its first observation and the recurrent state before step 0.
  void Begin(const std::vector<float>& observation, const std::vector<float>& h, const std::vector<float>& c);
  // One step: the action taken, its reward, whether the episode ended there, the next
  // observation, and the recurrent state after the step (the state for the next one).
  void Add(int action, float reward, bool terminal, const std::vector<float>& next_observation,
           const std::vector<float>& h, const std::vector<float>& c);
  // Ends an episode cut short without a terminal state (a timeout): its last partial
  // sequence is emitted, bootstrapping from the last observation.
  void Truncate();

  void set_policy_version(uint64_t version) { policy_version_ = version; }
  void set_actor_id(uint32_t id) { actor_id_ = id; }

 private:
  struct Step {
    std::vector<float> observation;  // before the step
    std::vector<float> h, c;         // state before the step
    int action;
    float reward;
    float discount;
  };
  void EmitFrom(size_t first, size_t count);

  const int length_;
  const int stride_;
  const int observation_size_;
  Emit emit_;
  std::vector<Step> episode_;
  std::vector<float> pending_observation_, pending_h_, pending_c_;
  size_t next_start_ = 0;
  uint64_t policy_version_ = 0;
  uint32_t actor_id_ = 0;
};

}  // namespace lsnav::common
