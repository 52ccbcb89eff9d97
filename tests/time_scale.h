#pragma once

#include <cstdlib>

namespace lsnav::tests {

// How much longer than usual the tests' waiting bounds may take: scripts/sanitize.sh sets
// LSNAV_TEST_TIME_SCALE, as the sanitized executables run a few times slower. Only bounds
// on waiting stretch; what a test asserts about the result does not.
inline double TimeScale() {
  const char* scale = std::getenv("LSNAV_TEST_TIME_SCALE");
  const double value = scale == nullptr ? 1.0 : std::atof(scale);
  return value >= 1.0 ? value : 1.0;
}

}  // namespace lsnav::tests
