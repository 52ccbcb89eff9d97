#pragma once

#include <cstdlib>

namespace lsnav::tests {

// How much longer than usual the tests' waiting bounds may take: scripts/sanitize.sh sets
// LSNAV_TEST_TIME_SCALE, as the sanitized executables run a few times slower. Only bounds
// on waiting stretch; what a test asserts about the result does not.
// Anything unreadable, below 1 or above 100 (inf, nan) counts as 1 or 100.
inline double TimeScale() {
  const char* scale = std::getenv("LSNAV_TEST_TIME_SCALE");
  const double value = scale == nullptr ? 1.0 : std::atof(scale);
  if (!(value >= 1.0)) return 1.0;
  return value <= 100.0 ? value : 100.0;
}

}  // namespace lsnav::tests
