#pragma once

#include <cstdint>

namespace lsnav::common {

// Every topic's samples carry this; a sample with another is from an incompatible build.
// 2: episode records travel as serialized protobuf; sequences say whether they start
// their episode.
inline constexpr uint32_t kSchemaVersion = 2;

}  // namespace lsnav::common
