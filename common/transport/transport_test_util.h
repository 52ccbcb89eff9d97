#pragma once

#include <unistd.h>

#include <chrono>
#include <thread>

#include "lsnav/proto/config.pb.h"

namespace lsnav::common {

// Transport tests run over shared memory only, so nothing leaves this host, each test
// process on its own domain (base + pid % 80) so that parallel CTest runs never meet.
inline proto::TransportOptions ShmOnlyTransport(int domain_base) {
  proto::TransportOptions o;
  o.set_domain_id(domain_base + getpid() % 80);
  o.set_kind(proto::SHM_ONLY);
  o.set_shm_segment_size_bytes(8 << 20);
  o.set_socket_buffer_bytes(4 << 20);
  return o;
}

// Polls `condition` for up to `seconds`.
template <typename Condition>
bool WaitFor(Condition condition, double seconds = 5.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace lsnav::common
