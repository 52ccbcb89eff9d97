#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "common/rl/sequence.h"
#include "common/transport/dds_participant.h"
#include "common/transport/rejections.h"

namespace lsnav::common {

// The shapes a valid sequence must have on this experiment.
struct SequenceShape {
  int length = 0;
  int observation_size = 0;
  int hidden_size = 0;  // 0 for an MLP
  uint64_t layout_hash = 0;
};

// Actor -> learner, on "lsnav_sequences": RELIABLE + KEEP_ALL with finite resource
// limits, so a slow learner means backpressure on write(), never silent loss. Each actor
// numbers its sequences from 1.
class SequencePublisher {
 public:
  static std::unique_ptr<SequencePublisher> Create(DdsParticipant* participant, const SequenceShape& shape,
                                                   uint32_t actor_id, std::string* error);
  ~SequencePublisher();
  // Blocks while the writer's history is full (up to the reliability's max blocking time).
  bool Publish(const Sequence& sequence);
  uint64_t sent() const { return next_number_ - 1; }
  int matched() const;

 private:
  struct Impl;
  explicit SequencePublisher(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  uint64_t next_number_ = 1;
};

// The learner's end: hands each valid sequence to `sink` (on Fast DDS's listener thread)
// and counts the rest by reason: experiment_id, schema_version, layout_hash, shape,
// non_finite, duplicate_or_out_of_order.
class SequenceSubscriber {
 public:
  using Sink = std::function<void(Sequence&&)>;
  static std::unique_ptr<SequenceSubscriber> Create(DdsParticipant* participant, const SequenceShape& shape,
                                                    Sink sink, std::string* error);
  ~SequenceSubscriber();
  const Rejections& rejections() const;
  // Accepted sequences per actor id.
  std::map<uint32_t, int64_t> received() const;

 private:
  struct Impl;
  explicit SequenceSubscriber(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lsnav::common
