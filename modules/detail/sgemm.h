#pragma once
/// A single-precision matrix product with AVX-512 register tiles, for the small and medium
/// shapes of the encoder (no torch headers).
///
/// Why: Debian's OpenBLAS 0.3.21 runs its Haswell (AVX2) kernels on this project's machines
/// (the environment pins OPENBLAS_CORETYPE, since older builds misbehave on some of these
/// processors), so it uses half of the vector width the processor has. This kernel asks the
/// processor itself (cpuid, through __builtin_cpu_supports) and is only used where AVX-512F is
/// there; elsewhere callers keep torch's products (see linear_rows.h).
///
/// Tiles of 6 rows x 64 columns (24 accumulator registers), the whole K at once (no K blocking:
/// the encoder's K is at most kt*C = 320), B read in place from its rows.
#include <cstdint>

namespace gin::modules::detail {

/// True when this processor has AVX-512F and GIN_DISABLE_AVX512=1 is not set (checked once;
/// the variable lets the torch fallbacks be run and compared on any machine).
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
