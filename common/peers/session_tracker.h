#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <map>
#include <utility>

namespace lsnav::common {

// The learner's per-actor-session bookkeeping of sequence numbers, with no DDS in it.
// Each (actor id, session) belongs to the DDS writer that first used it, so a peer that
// overheard a session cannot speak for it; numbers must rise, and by at most max_jump
// after a session's first sample (which may start anywhere: a resumed learner meets
// actors mid-count). So no single sample can shut a session out, as one numbered
// 2^64 - 1 did when any higher number was taken. At most max_sessions are remembered,
// the least recently heard forgotten first, so a flood of invented sessions is bounded.
class SessionTracker {
 public:
  SessionTracker(uint64_t max_jump, size_t max_sessions) : max_jump_(max_jump), max_sessions_(max_sessions) {}

  // nullptr if the sample may be taken (and then it is recorded), else the reason:
  // "session_writer", "duplicate_or_out_of_order", "sequence_jump". `participant` is the
  // writer's DDS participant, remembered for Vouches.
  const char* Check(uint32_t actor_id, uint64_t session, uint64_t writer, uint64_t participant, uint64_t number);
  // Whether this session has sent a sequence that was taken, from `participant`: what
  // makes its other topics (episode records) believable.
  bool Vouches(uint32_t actor_id, uint64_t session, uint64_t participant) const;
  size_t sessions() const { return sessions_.size(); }

  // Samples taken from each remembered (actor id, session): what "sent == received" is
  // judged on for an actor that was restarted (its id then spans several sessions).
  using Key = std::pair<uint32_t, uint64_t>;
  std::map<Key, int64_t> Taken() const;

 private:
  struct Entry {
    uint64_t writer = 0;
    uint64_t participant = 0;
    uint64_t last = 0;
    int64_t taken = 0;
    std::list<Key>::iterator age;
  };
  const uint64_t max_jump_;
  const size_t max_sessions_;
  std::map<Key, Entry> sessions_;
  std::list<Key> by_age_;  // most recently heard first
};

}  // namespace lsnav::common
