#pragma once
/// glibc's malloc gives freed memory back to the kernel once the top of the heap holds more than
/// 128 KiB free, and serves every block above its mmap threshold (at most 32 MiB) with a fresh
/// mapping that is unmapped again on free. A training step frees and reallocates the same
/// activations every step, so each step page-faults them back in and the kernel zeroes every
/// page again:
/// - the ensemble's K-times-larger tensors: a quarter of its time in page faults;
/// - BCO, which relabels and gathers the whole demonstration set every iteration: 16% of an
///   Acrobot-v1 run (11 s instead of 18 s with this policy);
/// - an image step 1, whose decoder activations over B x |Z| frames are 20-90 MiB each, above
///   any mmap threshold glibc accepts: 2.5 s a step at 64x64 (batch 100, |Z| = 7) without
///   mappings kept, 2.0 s with the 32 MiB threshold alone, 1.3 s with no mmap at all.
/// Keeping freed memory mapped removes that; the price is that the process keeps its peak heap.
/// The experiment runner and `ilpo bench train` set it for every run.

namespace ilpo::common {

/// Serves every block from the heap (no per-block mmap) and keeps up to 1 GiB of free heap top
/// mapped (process-wide; idempotent; a no-op without glibc).
void keep_freed_memory_mapped();

}  // namespace ilpo::common
