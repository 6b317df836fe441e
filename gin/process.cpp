#include "gin/process.h"

#include <dlfcn.h>
#include <malloc.h>

#include <cstdlib>
#include <limits>

namespace gin {

void limit_blas_threads() {
  if (std::getenv("OPENBLAS_NUM_THREADS") != nullptr) return;
  using SetThreads = void (*)(int);
  if (auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set(1);
}

void tune_allocator() {
  // glibc hands large freed blocks back to the OS and maps them again on the next update:
  // 150k-420k page faults per update in the authors' code (measured with it), and a fault
  // costs about 10 us on this kind of virtual machine. Blocks above the largest mmap threshold
  // (32 MiB) are always mmapped, and the paper-size encoder allocates many of those. So never
  // mmap, never trim: the heap grows to the peak of one update and is reused from then on
  // (measured: a 61 MB ReLU 175 ms -> 3 ms, one graph-conv block at B 1000 1.6 s -> 0.13 s).
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
}

void prepare_process() {
  limit_blas_threads();
  tune_allocator();
}

}  // namespace gin
