#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/rl/sequence.h"
#include "common/transport/dds_participant.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::common {

// Test support only (lsnav_transport_testing): a participant that speaks lsnav's topics
// with every field under the caller's control, as a buggy, stale or compromised peer
// would, plus raw bytes and a reader that never reads. The hostile-input tests use it to
// check that no sample can crash, poison, stall or fake a run.
class HostilePeer {
 public:
  // Joins `experiment_id`'s partition (or `partition` if given) on the transport. With
  // transport.security, the endpoints its permissions refuse are left out (see
  // RefusedEndpoints) and sending on them fails.
  static std::unique_ptr<HostilePeer> Create(const proto::TransportOptions& transport, const std::string& experiment_id,
                                             std::string* error, const std::string& partition = "");
  ~HostilePeer();

  struct SequenceHeader {
    std::string experiment_id;
    uint32_t schema_version = 0;
    uint64_t layout_hash = 0;
    uint32_t actor_id = 0;
    uint64_t session = 0;
    uint64_t sequence_number = 0;
  };
  bool SendSequence(const SequenceHeader& header, const Sequence& body);
  bool SendWeights(const std::string& experiment_id, uint64_t layout_hash, uint64_t session, uint64_t version,
                   const std::vector<float>& values);
  bool SendProgress(const std::string& experiment_id, uint64_t learner_session,
                    const std::vector<uint64_t>& actor_sessions, const std::vector<uint64_t>& taken);
  bool SendEpisode(const std::string& experiment_id, uint32_t actor_id, uint64_t session,
                   const proto::EpisodeRecord& record);
  // Bytes as the CDR payload of a sequence sample (after the 4-byte encapsulation header).
  bool SendRawSequence(const std::vector<uint8_t>& cdr);
  // A reliable KEEP_ALL sequence reader that never takes anything (finding 7).
  bool AddSilentSequenceReader();

  // What it overheard: the newest learner session (from weights) and actor sessions
  // with their actor ids and newest numbers (from sequences); 0 / empty until heard.
  uint64_t LearnerSession() const;
  // Weights samples it has taken, by the session they carry (its own writer's included:
  // a participant's reader matches its own writer).
  std::map<uint64_t, int64_t> WeightsHeardBySession() const;
  // Its endpoints DDS Security refused to create, as "lsnav_weights writer".
  const std::vector<std::string>& RefusedEndpoints() const;
  struct ActorSession {
    uint32_t actor_id = 0;
    uint64_t session = 0;
    uint64_t sequence_number = 0;
  };
  std::vector<ActorSession> ActorSessions() const;
  enum class Topic { kSequences, kRawSequences, kWeights, kProgress, kEpisodes };
  // Readers matched on its writer of `topic`.
  int Matched(Topic topic) const;
  // Writers its weights and sequence readers have matched.
  int HeardWriters() const;

 private:
  struct Impl;
  explicit HostilePeer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lsnav::common
