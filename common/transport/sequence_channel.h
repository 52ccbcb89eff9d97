#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "common/rl/sequence.h"
#include "common/rl/sequence_check.h"
#include "common/transport/dds_participant.h"
#include "common/transport/rejections.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::common {

// Actor -> learner, on "lsnav_sequences": RELIABLE, the learner's reader KEEP_ALL, so
// nothing is lost (the actor's writer is KEEP_LAST, twice the credit window, so that no
// other reader can hold it back).
// Flow control is by credit: the learner reports on "lsnav_ingest_progress" how many
// sequences it has taken from this actor, and the actor publishes only while fewer than
// `max_in_flight` are outstanding. So a slow learner slows the actors, and no history
// ever fills (a full KEEP_ALL reader stalls its writer for good in Fast DDS 2.9).
// Each actor process numbers its sequences from 1 within its session. Credit comes only
// from the learner the actor follows (CreditLedger).
class SequencePublisher {
 public:
  static std::unique_ptr<SequencePublisher> Create(DdsParticipant* participant, const SequenceShape& shape,
                                                   uint32_t actor_id, int max_in_flight, std::string* error);
  ~SequencePublisher();
  // True while the learner has granted room for another sequence.
  bool HasCredit() const;
  // Waits up to `timeout` for credit (a progress report or a match wakes it); HasCredit().
  bool WaitForCredit(std::chrono::milliseconds timeout) const;
  // Writes one sequence; call only with credit. False if Fast DDS refused it.
  bool Publish(const Sequence& sequence);
  // Waits until every matched reader has acknowledged everything written; false on timeout.
  bool Flush(std::chrono::milliseconds timeout);
  uint64_t sent() const { return next_number_ - 1; }
  // Sequences the learner says it has taken from this session.
  uint64_t taken() const;
  // A learner is matched and the followed one has reported within the last two seconds.
  bool LearnerPresent() const;
  // Progress reports refused: other_learner (a second live learner session), shape.
  const Rejections& rejections() const;
  int matched() const;

 private:
  struct Impl;
  explicit SequencePublisher(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  uint64_t next_number_ = 1;
};

// The learner's end. Its ingest thread takes sequences from the reader's history and
// reports what it took; while it does not (the replay's rate limiter says wait) no credit
// comes back and the actors stop publishing: backpressure end to end, through credit,
// not through a full history. Invalid samples are dropped and counted by reason:
// experiment_id, schema_version, layout_hash, those of SequenceRejection (shape,
// non_finite, action, reward, ...) and of SessionTracker (session_writer,
// duplicate_or_out_of_order, sequence_jump).
class SequenceSubscriber {
 public:
  static std::unique_ptr<SequenceSubscriber> Create(DdsParticipant* participant, const SequenceShape& shape,
                                                    std::string* error);
  ~SequenceSubscriber();
  // The next valid sequence, waiting up to `timeout`; false if none came. Reports what
  // it has taken to the actors (their credit). One thread.
  bool Take(std::chrono::milliseconds timeout, Sequence* sequence);
  // Reports progress if it is due, for an ingest thread that is not taking (its replay
  // is full for now): the actors must not take a busy learner for a gone one.
  void KeepAlive();
  const Rejections& rejections() const;
  // Accepted sequences per actor id.
  std::map<uint32_t, int64_t> received() const;
  // Accepted sequences per (actor id, session), for the sessions still remembered.
  std::map<std::pair<uint32_t, uint64_t>, int64_t> received_by_session() const;
  // Whether this actor session has had a sequence taken from DDS participant
  // `participant` (EpisodeOrigin::participant). Thread-safe.
  bool Vouches(uint32_t actor_id, uint64_t session, uint64_t participant) const;

 private:
  struct Impl;
  explicit SequenceSubscriber(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lsnav::common
