#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "lsnav/proto/config.pb.h"

namespace lsnav::common {

// One process's Fast DDS participant on the experiment's domain, with its publisher and
// subscriber in the experiment's partition, so two runs on one LAN never mix. It starts
// from the factory's default participant QoS, so FASTRTPS_DEFAULT_PROFILES_FILE still
// applies, then sets the transports the options ask for (SHM segment and socket buffers
// sized for multi-megabyte weight samples), the discovery (multicast, a discovery server
// or initial peers) and, with options.security, DDS Security. Fast DDS types stay behind
// this header.
class DdsParticipant {
 public:
  struct Entities;  // Fast DDS objects, for the channels in this folder

  // nullptr and `error` if Fast DDS refuses the participant. `partition` defaults to the
  // experiment id; tests set another to play a misconfigured peer.
  static std::unique_ptr<DdsParticipant> Create(const proto::TransportOptions& options,
                                                const std::string& experiment_id, const std::string& name,
                                                std::string* error, const std::string& partition = "");
  ~DdsParticipant();

  Entities& entities() { return *entities_; }
  const std::string& experiment_id() const { return experiment_id_; }
  // Random per process: stamped on every sample, so a restarted peer is told apart from
  // the one it replaces (its numbers and versions may start again lower).
  uint64_t session() const { return session_; }

 private:
  DdsParticipant(std::unique_ptr<Entities> entities, std::string experiment_id);
  std::unique_ptr<Entities> entities_;
  std::string experiment_id_;
  uint64_t session_;
};

}  // namespace lsnav::common
