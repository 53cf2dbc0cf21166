#pragma once

namespace usv::nn {

// Keeps the buffers a training run frees in the process's heap for its next allocation,
// instead of returning them to the kernel.
//
// Why: glibc serves a large allocation (above its mmap threshold, 128 KiB at first) with a
// fresh mmap and unmaps it on free. A PPO iteration resizes every layer's buffers between
// the rollout's batch (n_envs columns) and the update's minibatch (a conv layer's im2col
// matrix is 8 MB at 512 samples), and Eigen's products allocate their packing blocks per
// call, so the same megabytes were unmapped and faulted in again, page by page, every
// iteration: about 8,000 page faults per generalist iteration, and the update ran 1.4-1.7x
// faster without them (common/rl/README.md, "Against PyTorch"). With a fixed 32 MiB threshold (glibc's largest)
// and no trimming, freed blocks stay in the heap and are reused. The cost is that the
// process keeps its peak heap size until it exits, which a training run reaches anyway.
//
// Process-wide (mallopt), so the training entry points call it, not the library: `usv
// train` and the benchmarks. A no-op where the C library is not glibc.
void keep_freed_buffers_in_heap();

}  // namespace usv::nn
