#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>

#include "lsnav/proto/episode.pb.h"

namespace lsnav::common {

// Who sent an episode record: its actor id and session as the sample claims them, and
// the DDS participant it really came from.
struct EpisodeOrigin {
  uint32_t actor_id = 0;
  uint64_t session = 0;
  uint64_t participant = 0;
};

// Episode records wait here until the session they claim is vouched for (it has sent a
// sequence the learner took, from the same participant), so that records from a peer
// that sends no training data never reach the success rate. An honest actor's first
// records can arrive before its first sequence (its episodes are short, or it has no
// credit yet), so they wait rather than being dropped; a record not vouched for within
// `max_wait`, or beyond `capacity` waiting, is dropped and counted. Thread-safe.
class PendingEpisodes {
 public:
  using Clock = std::chrono::steady_clock;
  using Vouch = std::function<bool(const EpisodeOrigin&)>;
  using Sink = std::function<void(const EpisodeOrigin&, const proto::EpisodeRecord&)>;

  PendingEpisodes(size_t capacity, Clock::duration max_wait) : capacity_(capacity), max_wait_(max_wait) {}

  // False (and dropped) if `capacity` records already wait.
  bool Add(const EpisodeOrigin& origin, const proto::EpisodeRecord& record, Clock::time_point now);
  // Hands every vouched-for record to `sink`, in arrival order, and drops those that
  // waited too long; returns how many were dropped.
  int Release(const Vouch& vouch, const Sink& sink, Clock::time_point now);
  size_t size() const;

 private:
  struct Waiting {
    EpisodeOrigin origin;
    proto::EpisodeRecord record;
    Clock::time_point since;
  };
  const size_t capacity_;
  const Clock::duration max_wait_;
  mutable std::mutex mutex_;
  std::deque<Waiting> waiting_;
};

}  // namespace lsnav::common
