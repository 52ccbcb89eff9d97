#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace lsnav::common {

// Samples Fast DDS itself drops before any channel sees them, counted by reason:
// - "oversize": bigger than its type's maximum, refused by the reader's preallocated
//   history (Fast DDS says so only in its log, which is why its log is routed here);
// - "malformed": the CDR would not deserialize (truncated, a length of 0xFFFFFFFF).
// Process-wide, as Fast DDS's log and type registry are. Thread-safe.
class DdsDrops {
 public:
  // Routes Fast DDS's log through spdlog (each distinct message: the first, then every
  // 100th, so a flood of bad samples cannot drown the log) and starts counting. Idempotent.
  static void Install();
  static void Count(const std::string& reason);
  static std::map<std::string, int64_t> Counts();
};

}  // namespace lsnav::common
