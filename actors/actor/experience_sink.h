#pragma once

#include <chrono>

#include "common/rl/sequence.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::actors {

// Where an actor's experience goes: the learner's replay and run records (in-process) or
// the sequence and episode-stats channels (Fast DDS). Called from the actor's thread;
// ActorLoop decides what to send when, the sink only says whether it could.
class ExperienceSink {
 public:
  virtual ~ExperienceSink() = default;
  // Whether a learner is there to take experience now. While it is not, the actor keeps
  // what it makes (bounded) instead of waiting for it.
  virtual bool LearnerPresent() const = 0;
  // Whether the learner has room for one more sequence now (credit, rate limiter).
  virtual bool HasRoom() = 0;
  // Waits up to `timeout` for room; HasRoom().
  virtual bool WaitForRoom(std::chrono::milliseconds timeout) = 0;
  // Hands one sequence over; call only with room. False if it was refused.
  virtual bool Send(const common::Sequence& sequence) = 0;
  // Hands one finished episode over; false if it could not be (no learner to take it).
  virtual bool SendEpisode(const proto::EpisodeRecord& record, const proto::Trajectory& trajectory) = 0;
  // At the end: waits up to `timeout` until the learner has everything sent.
  virtual bool Flush(std::chrono::milliseconds timeout) = 0;
};

}  // namespace lsnav::actors
