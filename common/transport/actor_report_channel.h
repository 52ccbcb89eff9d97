#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "common/transport/dds_participant.h"
#include "common/transport/rejections.h"

namespace lsnav::common {

// Actor -> learner, on "lsnav_actor_reports": what an actor says it has sent. RELIABLE,
// newest first (KEEP_LAST): only the latest count matters, and the last one, written
// after the actor's final flush, is waited for until the learner acknowledges it.
class ActorReportPublisher {
 public:
  static std::unique_ptr<ActorReportPublisher> Create(DdsParticipant* participant, uint32_t actor_id,
                                                      std::string* error);
  ~ActorReportPublisher();
  // `stopped`: the last report; returns once the learner has acknowledged it, or false
  // after `timeout_ms` (it may still arrive: Fast DDS 2.9.1 under load has been seen not to
  // acknowledge one that did).
  bool Publish(int64_t sequences_sent, uint64_t weights_version, bool stopped, int timeout_ms = 3000);

 private:
  struct Impl;
  explicit ActorReportPublisher(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

struct ActorReport {
  uint32_t actor_id = 0;
  uint64_t session = 0;
  uint64_t participant = 0;  // as EpisodeOrigin::participant: the writer's DDS participant
  int64_t sequences_sent = 0;
  uint64_t weights_version = 0;
  bool stopped = false;
};

// The learner's end: keeps each actor session's newest report. A session belongs to the
// first participant that reports it, and its count never goes down; the rest are counted
// by reason (experiment_id, schema_version, session, sequences_sent, participant,
// too_many_sessions) and dropped.
class ActorReportSubscriber {
 public:
  static std::unique_ptr<ActorReportSubscriber> Create(DdsParticipant* participant, std::string* error);
  ~ActorReportSubscriber();
  // Keyed (actor id, session). Thread-safe.
  std::map<std::pair<uint32_t, uint64_t>, ActorReport> Latest() const;
  const Rejections& rejections() const;

 private:
  struct Impl;
  explicit ActorReportSubscriber(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lsnav::common
