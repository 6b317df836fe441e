#include "modules/detail/sgemm.h"

#include <immintrin.h>

#include <cstdlib>
#include <string>

namespace gin::modules::detail {

namespace {

constexpr int kRows = 6;     // rows per register tile
constexpr int kVectors = 4;  // 16-float vectors per register tile (64 columns)

/// One tile: rows [0, R) of A and the `V` vectors of columns starting at b (the last one
/// masked by `tail`), for the whole K.
template <int R, int V, bool TransA>
__attribute__((target("avx512f"), always_inline)) inline void tile(
    int64_t k, const float* a, int64_t lda, const float* b, int64_t ldb, const float* bias,
    float* c, int64_t ldc, const float* add, int64_t ldadd, bool relu, __mmask16 tail) {
  __m512 acc[R][V];
#pragma GCC unroll 8
  for (int r = 0; r < R; ++r)
#pragma GCC unroll 4
    for (int v = 0; v < V; ++v) acc[r][v] = _mm512_setzero_ps();
  for (int64_t p = 0; p < k; ++p) {
    const float* brow = b + p * ldb;
    __m512 bv[V];
#pragma GCC unroll 4
    for (int v = 0; v < V; ++v)
      bv[v] =
          v + 1 < V ? _mm512_loadu_ps(brow + 16 * v) : _mm512_maskz_loadu_ps(tail, brow + 16 * v);
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) {
      const __m512 av = _mm512_set1_ps(TransA ? a[p * lda + r] : a[r * lda + p]);
#pragma GCC unroll 4
      for (int v = 0; v < V; ++v) acc[r][v] = _mm512_fmadd_ps(av, bv[v], acc[r][v]);
    }
  }
#pragma GCC unroll 4
  for (int v = 0; v < V; ++v) {
    const __mmask16 m = v + 1 < V ? __mmask16(0xFFFF) : tail;
    const __m512 bias_v =
        bias != nullptr ? _mm512_maskz_loadu_ps(m, bias + 16 * v) : _mm512_setzero_ps();
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) {
      float* out = c + r * ldc + 16 * v;
      __m512 y = _mm512_add_ps(acc[r][v], bias_v);
      if (add != nullptr) y = _mm512_add_ps(y, _mm512_maskz_loadu_ps(m, add + r * ldadd + 16 * v));
      if (relu) y = _mm512_max_ps(y, _mm512_setzero_ps());
      _mm512_mask_storeu_ps(out, m, y);
    }
  }
}

template <int V, bool TransA>
__attribute__((target("avx512f"))) void column_panel(int64_t m, int64_t k, const float* a,
                                                     int64_t lda, const float* b, int64_t ldb,
                                                     const float* bias, float* c, int64_t ldc,
                                                     const float* add, int64_t ldadd, bool relu,
                                                     __mmask16 tail) {
  // Row i of the product starts at a + i * lda (A row-major) or at a + i (A stored transposed).
  const int64_t row_step = TransA ? 1 : lda;
  int64_t i = 0;
  for (; i + kRows <= m; i += kRows)
    tile<kRows, V, TransA>(k, a + i * row_step, lda, b, ldb, bias, c + i * ldc, ldc,
                           add == nullptr ? nullptr : add + i * ldadd, ldadd, relu, tail);
  const float* ai = a + i * row_step;
  float* ci = c + i * ldc;
  const float* addi = add == nullptr ? nullptr : add + i * ldadd;
  switch (m - i) {
    case 5:
      tile<5, V, TransA>(k, ai, lda, b, ldb, bias, ci, ldc, addi, ldadd, relu, tail);
      break;
    case 4:
      tile<4, V, TransA>(k, ai, lda, b, ldb, bias, ci, ldc, addi, ldadd, relu, tail);
      break;
    case 3:
      tile<3, V, TransA>(k, ai, lda, b, ldb, bias, ci, ldc, addi, ldadd, relu, tail);
      break;
    case 2:
      tile<2, V, TransA>(k, ai, lda, b, ldb, bias, ci, ldc, addi, ldadd, relu, tail);
      break;
    case 1:
      tile<1, V, TransA>(k, ai, lda, b, ldb, bias, ci, ldc, addi, ldadd, relu, tail);
      break;
    default:
      break;
  }
}

}  // namespace

bool sgemm_available() {
  static const bool available = [] {
    const char* off = std::getenv("GIN_DISABLE_AVX512");
    return __builtin_cpu_supports("avx512f") && (off == nullptr || std::string(off) != "1");
  }();
  return available;
}

namespace {
template <bool TransA>
void product(int64_t m, int64_t n, int64_t k, const float* a, int64_t lda, const float* b,
             int64_t ldb, const float* bias, float* c, int64_t ldc, const float* add, int64_t ldadd,
             bool relu) {
  for (int64_t j = 0; j < n; j += 16 * kVectors) {
    const int64_t cols = n - j < 16 * kVectors ? n - j : 16 * kVectors;
    const int vectors = static_cast<int>((cols + 15) / 16);
    const int last = static_cast<int>(cols - 16 * (vectors - 1));  // 1..16 columns
    const __mmask16 tail = static_cast<__mmask16>(last == 16 ? 0xFFFF : (1u << last) - 1);
    const float* bj = b + j;
    const float* biasj = bias != nullptr ? bias + j : nullptr;
    float* cj = c + j;
    const float* addj = add == nullptr ? nullptr : add + j;
    switch (vectors) {
      case 4:
        column_panel<4, TransA>(m, k, a, lda, bj, ldb, biasj, cj, ldc, addj, ldadd, relu, tail);
        break;
      case 3:
        column_panel<3, TransA>(m, k, a, lda, bj, ldb, biasj, cj, ldc, addj, ldadd, relu, tail);
        break;
      case 2:
        column_panel<2, TransA>(m, k, a, lda, bj, ldb, biasj, cj, ldc, addj, ldadd, relu, tail);
        break;
      default:
        column_panel<1, TransA>(m, k, a, lda, bj, ldb, biasj, cj, ldc, addj, ldadd, relu, tail);
        break;
    }
  }
}
}  // namespace

void sgemm(int64_t m, int64_t n, int64_t k, const float* a, int64_t lda, const float* b,
           int64_t ldb, const float* bias, float* c, int64_t ldc, bool accumulate, bool relu) {
  product<false>(m, n, k, a, lda, b, ldb, bias, c, ldc, accumulate ? c : nullptr, ldc, relu);
}

void sgemm_add(int64_t m, int64_t n, int64_t k, const float* a, int64_t lda, const float* b,
               int64_t ldb, const float* bias, float* c, int64_t ldc, const float* add,
               int64_t ldadd, bool relu) {
  product<false>(m, n, k, a, lda, b, ldb, bias, c, ldc, add, ldadd, relu);
}

void sgemm_tn(int64_t m, int64_t n, int64_t k, const float* a, int64_t lda, const float* b,
              int64_t ldb, float* c, int64_t ldc, bool accumulate) {
  // The reduction runs over K (often many rows): chunks of it keep A's and B's rows in cache
  // while every tile of C passes over them.
  constexpr int64_t kChunk = 256;
  for (int64_t p = 0; p < k; p += kChunk) {
    const int64_t len = k - p < kChunk ? k - p : kChunk;
    product<true>(m, n, len, a + p * lda, lda, b + p * ldb, ldb, nullptr, c, ldc,
                  accumulate || p > 0 ? c : nullptr, ldc, false);
  }
}

__attribute__((target("avx512f"))) void add_column_sums(float* __restrict acc,
                                                        const float* __restrict x, int64_t rows,
                                                        int64_t n) {
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t j = 0; j < n; ++j) acc[j] += x[r * n + j];
}

}  // namespace gin::modules::detail
