#pragma once
/// Process-wide settings for the executables (gin, gin-drive, benchmarks). Library code never
/// calls these; they change global state (environment, BLAS, malloc).

namespace gin {

/// Call first in main(): holds OpenBLAS at one thread and keeps freed memory in the process.
///
/// The BLAS kernels are left to OpenBLAS (and OPENBLAS_CORETYPE): on AMD CPUs with AVX-512,
/// Debian's OpenBLAS 0.3.21 runs its Haswell kernels; its SkylakeX kernels measured twice as
/// fast here (acting at batch 1: 1.16 -> 0.68 ms), but older OpenBLAS builds are known to compute
/// wrong results or crash on some of these processors, so they are not forced.
void prepare_process();

/// Debian's OpenBLAS (pthread build) ignores torch::set_num_threads and starts one thread per
/// core; with torch's threads on top, 2 cores oversubscribe. Holds it at one thread unless
/// OPENBLAS_NUM_THREADS is set.
void limit_blas_threads();

/// Keeps freed memory in the process (mallopt: no mmap, no trim): avoids page-fault storms.
void tune_allocator();

}  // namespace gin
