#pragma once

#include <cstdint>
#include <string>

namespace lsnav::actors {

// An id for an actor started without --actor-id (compose replicas, actors on other
// hosts), so that nobody numbers them: a 31-bit hash of the machine id, the host name
// (a container's is its own) and the process id. Two actors clash with probability
// about n^2 / 2^32; a clash still keeps their sequences apart (each process has its own
// random session), only their per-id counts merge.
uint32_t AutoActorId();

// The hash itself, for given identity parts.
uint32_t ActorIdFromIdentity(const std::string& machine_id, const std::string& host_name, int64_t pid);

}  // namespace lsnav::actors
