#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

namespace lsnav::common {

// Which weights an actor applies, with no DDS in it. It follows one learner: the session
// and DDS writer of the first acceptable weights. From it, only versions that move
// forward plausibly are taken (at most max_updates_per_s x the time since the last one,
// plus a slack), so a sample stamped 2^64 - 2 cannot freeze the actor on it. Weights
// of another session or writer are rejected while the followed learner is alive (heard
// within `lease`); after that the first acceptable one is followed, at any version, so a
// learner resumed from an older checkpoint is followed. Non-finite weights, and
// degenerate ones (all equal, such as all zero), are refused from anyone.
class WeightsFollower {
 public:
  using Clock = std::chrono::steady_clock;

  enum class Verdict {
    kApply,
    kSwitch,          // apply, and a new learner is followed from now on
    kNonFinite,
    kDegenerate,
    kOtherLearner,
    kStale,           // not newer than what is applied
    kVersionJump,
  };

  struct Options {
    Clock::duration lease = std::chrono::seconds(10);
    double max_updates_per_s = 10000;
    uint64_t version_slack = 100000;
  };

  explicit WeightsFollower(Options options) : options_(options) {}

  Verdict Offer(uint64_t session, uint64_t writer, uint64_t version, const std::vector<float>& values,
                Clock::time_point now);
  // The followed learner was heard within the lease (by weights or, through Heard, by
  // anything else it sends).
  bool Alive(Clock::time_point now) const { return following_ && now - heard_ < options_.lease; }
  // Anything else the followed learner was heard to send keeps its lease.
  void Heard(uint64_t session, Clock::time_point now) {
    if (following_ && session == session_) heard_ = now;
  }
  // The followed writer is gone (DDS unmatched it): the next acceptable weights are followed.
  void Forget(uint64_t writer) {
    if (writer == writer_) following_ = false;
  }
  uint64_t session() const { return session_; }
  uint64_t version() const { return version_; }

  static const char* Name(Verdict verdict);

 private:
  const Options options_;
  bool following_ = false;
  uint64_t session_ = 0, writer_ = 0, version_ = 0;
  Clock::time_point heard_, applied_at_;
};

}  // namespace lsnav::common
