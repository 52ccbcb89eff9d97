#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/rl/policy_weights.h"
#include "common/transport/dds_participant.h"
#include "common/transport/rejections.h"

namespace lsnav::common {

// Learner -> actors, on "lsnav_weights": RELIABLE + TRANSIENT_LOCAL + KEEP_LAST(1) on both
// ends, so an actor that joins late, or restarts, gets the newest weights at once and
// never a backlog of stale ones.
class WeightsPublisher {
 public:
  static std::unique_ptr<WeightsPublisher> Create(DdsParticipant* participant, uint64_t layout_hash,
                                                  std::string* error);
  ~WeightsPublisher();
  // Stamps the sample with this process's session and the wall-clock time.
  bool Publish(uint64_t version, const std::vector<float>& weights);
  // Waits until every matched reader has acknowledged what was published; false on
  // timeout (a reader that never acknowledges cannot hold the learner longer).
  bool Flush(std::chrono::milliseconds timeout);
  // Readers currently matched.
  int matched() const;

 private:
  struct Impl;
  explicit WeightsPublisher(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The actor's end: keeps the newest weights its WeightsFollower takes (one learner
// session and writer, versions moving forward plausibly, a switch only once the followed
// learner has been silent; common/peers/weights_follower.h). A sample from another
// experiment, with another schema or layout, the wrong size, non-finite or degenerate
// values, from a second live learner or with an implausible version jump is rejected and
// counted by reason; a learner switch is logged.
class WeightsSubscriber {
 public:
  static std::unique_ptr<WeightsSubscriber> Create(DdsParticipant* participant, uint64_t layout_hash,
                                                   int64_t num_floats, std::string* error);
  ~WeightsSubscriber();
  // Moves out the newest weights if they arrived since the last call. Thread-safe.
  bool TakeNewer(PolicyWeights* weights);
  // Waits up to `timeout` for weights not yet taken; true if there are some.
  bool WaitForNewer(std::chrono::milliseconds timeout);
  const Rejections& rejections() const;

 private:
  struct Impl;
  explicit WeightsSubscriber(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lsnav::common
