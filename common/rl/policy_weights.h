#pragma once

#include <cstdint>
#include <vector>

namespace lsnav::common {

// One broadcast of the learner's online weights, as an actor receives it.
struct PolicyWeights {
  uint64_t version = 0;         // the learner's update count when it was taken
  int64_t publish_time_ns = 0;  // the learner's CLOCK_REALTIME when it was handed over
  std::vector<float> values;
};

}  // namespace lsnav::common
