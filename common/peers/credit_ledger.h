#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>

namespace lsnav::common {

// The actor's side of the sequence flow control, with no DDS in it. The learner reports
// how many sequences of this actor session it has taken; the actor may send while fewer
// than max_in_flight are unaccounted for.
//
// What it trusts, and why:
// - Only the learner it follows: the session and the DDS writer that first reported it.
//   Another live learner's reports are rejected, so a second (or forged) learner cannot
//   grant credit. A switch happens only once the followed learner has been silent for
//   `lease` (a resumed learner is a new session), and it is reported to the caller.
// - Reported counts never above what was sent, and never backwards: a forged "taken =
//   2^40" can at most settle what was really sent, so credit never exceeds max_in_flight.
// On a switch, everything sent before it is written off (the old learner is gone and what
// it held with it), and the new learner's count from then on is what settles the rest; the
// count it reported at the switch is already inside what was written off.
class CreditLedger {
 public:
  using Clock = std::chrono::steady_clock;

  enum class Report {
    kAccepted,
    kSwitched,       // a new learner is followed from now on
    kOtherLearner,   // another session or writer while the followed one is alive
  };

  CreditLedger(int max_in_flight, Clock::duration lease) : max_in_flight_(max_in_flight), lease_(lease) {}

  void OnSent() { ++sent_; }
  // A progress report: `taken` of this actor session by learner `session`, written by
  // the DDS writer `writer` (any stable id of it).
  Report OnProgress(uint64_t session, uint64_t writer, uint64_t taken, Clock::time_point now);

  bool HasCredit() const { return following_ && sent_ - settled() < static_cast<uint64_t>(max_in_flight_); }
  // The followed learner reported within the lease.
  bool LearnerPresent(Clock::time_point now) const { return following_ && now - heard_ < lease_; }
  uint64_t sent() const { return sent_; }
  // Sequences taken by the followed learner or written off at a switch, at most those
  // sent: the new learner may still take some that were written off.
  uint64_t settled() const { return std::min(sent_, written_off_ + (taken_ - taken_at_switch_)); }
  uint64_t learner_session() const { return session_; }

 private:
  const int max_in_flight_;
  const Clock::duration lease_;
  uint64_t sent_ = 0;
  bool following_ = false;
  uint64_t session_ = 0, writer_ = 0;
  Clock::time_point heard_;
  uint64_t written_off_ = 0;      // sent before the followed learner was first heard
  uint64_t taken_at_switch_ = 0;  // its count then
  uint64_t taken_ = 0;            // its newest count (monotone, at most sent_)
};

}  // namespace lsnav::common
