#include "actors/actor/auto_actor_id.h"

#include <unistd.h>

#include <climits>
#include <fstream>

namespace lsnav::actors {

uint32_t ActorIdFromIdentity(const std::string& machine_id, const std::string& host_name, int64_t pid) {
  const std::string key = machine_id + '\n' + host_name + '\n' + std::to_string(pid);
  uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a
  for (unsigned char c : key) h = (h ^ c) * 0x100000001b3ULL;
  return static_cast<uint32_t>((h ^ (h >> 32)) & 0x7fffffffU);
}

uint32_t AutoActorId() {
  // 32 hex digits; absent in many containers, where the host name decides. Read at most
  // 64 characters, whatever the file holds.
  char machine_id[65] = {};
  std::ifstream("/etc/machine-id").read(machine_id, sizeof(machine_id) - 1);
  std::string machine(machine_id);
  machine.erase(machine.find_last_not_of(" \t\r\n") + 1);  // the file ends in a newline
  char host[HOST_NAME_MAX + 1] = {};
  gethostname(host, sizeof(host) - 1);
  return ActorIdFromIdentity(machine, host, static_cast<int64_t>(getpid()));
}

}  // namespace lsnav::actors
