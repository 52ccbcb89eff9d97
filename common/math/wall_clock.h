#pragma once

#include <chrono>
#include <cstdint>

namespace lsnav::common {

// CLOCK_REALTIME, the one clock two processes (or NTP-synced hosts) share: weight samples
// are stamped with it at write() and the actors subtract it at apply.
inline int64_t WallClockNanoseconds() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
inline double WallClockSeconds() { return WallClockNanoseconds() * 1e-9; }

}  // namespace lsnav::common
