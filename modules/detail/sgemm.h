#pragma once
/// A single-precision matrix product with register tiles for the small and medium shapes of the
/// encoder and the GRUs (no torch headers), in two instruction sets: AVX-512F (6 rows x 64
/// columns, 24 accumulators) and AVX2 with FMA (6 rows x 16 columns, 12 accumulators, the
/// 16 registers of that set). The whole K at once (no K blocking: the encoder's K is at most
/// kt*C = 320), B read in place from its rows.
///
/// Why: the products are fused with bias, addend and ReLU, and serve the module kernels of
/// detail/ (graph block, GRU rollouts), which avoid torch's per-operator passes and autograd
/// nodes. On AVX-512 processors Debian's OpenBLAS 0.3.21 also runs its Haswell (AVX2) kernels
/// (the environment pins OPENBLAS_CORETYPE), half of the vector width there.
///
/// The instruction set is chosen once per process (kernel_isa): the widest this processor has
/// (cpuid, through __builtin_cpu_supports), or the one GIN_KERNELS names: `avx512`, `avx2`,
/// `off` (torch's operators everywhere) or `auto` (the default). Tests may switch it with
/// ScopedKernelIsa to compare every form on one machine.
#include <cstdint>

namespace gin::modules::detail {

/// The instruction sets the kernels have forms for, narrowest first.
enum class KernelIsa { off, avx2, avx512 };

/// "off", "avx2" or "avx512".
const char* kernel_isa_name(KernelIsa isa);

/// The widest set this processor runs (off when it has neither AVX-512F nor AVX2 with FMA).
KernelIsa processor_kernel_isa();

/// The set the kernels use now: GIN_KERNELS when set (gin::Error naming the variable, its value
/// and what is allowed when it is not one of them, or names a set this processor lacks), else
/// processor_kernel_isa().
KernelIsa kernel_isa();

/// Switches kernel_isa for this process while it lives (tests and benchmarks; not thread-safe
/// against products running at the same time). gin::Error for a set this processor lacks.
class ScopedKernelIsa {
 public:
  explicit ScopedKernelIsa(KernelIsa isa);
  ~ScopedKernelIsa();
  ScopedKernelIsa(const ScopedKernelIsa&) = delete;
  ScopedKernelIsa& operator=(const ScopedKernelIsa&) = delete;

 private:
  KernelIsa previous_;
};

/// True when kernel_isa() is not off: the products below and the kernels built on them run.
bool sgemm_available();

/// C[M, N] = A[M, K] B[K, N] (+ bias[N] when bias is not null) (+ the old C when accumulate),
/// all row-major with the given leading dimensions; optionally ReLU on the result.
/// Requires sgemm_available().
void sgemm(int64_t m, int64_t n, int64_t k, const float* a, int64_t lda, const float* b,
           int64_t ldb, const float* bias, float* c, int64_t ldc, bool accumulate, bool relu);

/// As sgemm, with a separate addend: C = A B (+ bias) + D (ReLU if asked), D [M, N] with
/// leading dimension ldadd (0 repeats one row for every row; D may be C itself).
void sgemm_add(int64_t m, int64_t n, int64_t k, const float* a, int64_t lda, const float* b,
               int64_t ldb, const float* bias, float* c, int64_t ldc, const float* add,
               int64_t ldadd, bool relu);

/// C[M, N] = A^T B (+ the old C when accumulate) with A stored [K, M] (row-major, leading
/// dimension lda) and B [K, N]: the weight-gradient form, a reduction over K rows (taken in
/// chunks that stay in cache). Requires sgemm_available().
void sgemm_tn(int64_t m, int64_t n, int64_t k, const float* a, int64_t lda, const float* b,
              int64_t ldb, float* c, int64_t ldc, bool accumulate);

/// acc[N] += the column sums of x [rows, N] (row-major, leading dimension N): the bias gradient
/// that goes with sgemm_tn's weight gradient.
void add_column_sums(float* acc, const float* x, int64_t rows, int64_t n);

}  // namespace gin::modules::detail
