#pragma once

#include <vector>

namespace lsnav::actors::sim {

// Sorts non-NaN floats ascending into std::sort's order (-0 before +0, which std::sort
// holds equal), by an LSD radix sort of their bit patterns: several times faster on the
// million values the range noise's quantile table sorts at every process's first scan,
// a restarted actor's too.
void SortFloats(std::vector<float>* values);

}  // namespace lsnav::actors::sim
