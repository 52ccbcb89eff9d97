#pragma once

#include <malloc.h>

namespace lsnav::learner {

// Process-wide, so called from main() of the processes that train (lsnav-learner, lsnav).
// libtorch frees and re-allocates tensors of hundreds of KB on every update; glibc's
// defaults hand them back to the kernel each time, and the page faults cost the learner
// process ~15% of its updates (measured). Keep freed memory in the heap instead.
inline void KeepFreedTensorMemoryInTheHeap() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace lsnav::learner
