#include "ilpo/common/allocation_policy.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ilpo::common {

void keep_freed_memory_mapped() {
#if defined(__GLIBC__)
  // No block gets its own mapping: glibc caps the mmap threshold at 32 MiB, and an image step's
  // largest activations are bigger, so a threshold alone still maps and zeroes them every step.
  // (glibc still falls back to mmap when the heap cannot grow.) Up to 1 GiB of free heap top
  // stays mapped.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // Grow the heap 64 MiB at a time, not by each request: growth in small steps faults in fresh
  // pages every step while the heap settles (28k instead of 222k page faults in `ilpo bench
  // train --only ensemble` with glibc's tunables set this way).
  mallopt(M_TOP_PAD, 64 << 20);
#endif
}

}  // namespace ilpo::common
