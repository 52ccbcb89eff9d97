#pragma once

#include <cstdint>

namespace lsnav::common {

// Every topic's samples carry this; a sample with another is from an incompatible build.
inline constexpr uint32_t kSchemaVersion = 1;

}  // namespace lsnav::common
