#include "modules/detail/sgemm.h"

#include <immintrin.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <string>

#include "gin/error.h"

namespace gin::modules::detail {

// ---------------------------------------------------------------------------------------------
// Which instruction set runs.

const char* kernel_isa_name(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::avx512:
      return "avx512";
    case KernelIsa::avx2:
      return "avx2";
    default:
      return "off";
  }
}

KernelIsa processor_kernel_isa() {
  static const KernelIsa isa = [] {
    if (__builtin_cpu_supports("avx512f")) return KernelIsa::avx512;
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return KernelIsa::avx2;
    return KernelIsa::off;
  }();
  return isa;
}

namespace {

void check_runs_here(KernelIsa isa, const std::string& origin) {
  const KernelIsa here = processor_kernel_isa();
  if (static_cast<int>(isa) <= static_cast<int>(here)) return;
  std::string allowed = "auto, off";
  if (here != KernelIsa::off) allowed += ", avx2";
  if (here == KernelIsa::avx512) allowed += ", avx512";
  throw Error(origin + kernel_isa_name(isa) + ": this processor has " +
              (here == KernelIsa::off ? std::string("neither AVX-512F nor AVX2 with FMA")
                                      : std::string("only ") + kernel_isa_name(here)) +
              " (allowed here: " + allowed + ")");
}

KernelIsa isa_from_environment() {
  const char* value = std::getenv("GIN_KERNELS");
  if (value == nullptr || std::string(value).empty() || std::string(value) == "auto")
    return processor_kernel_isa();
  const std::string v(value);
  for (KernelIsa isa : {KernelIsa::off, KernelIsa::avx2, KernelIsa::avx512})
    if (v == kernel_isa_name(isa)) {
      check_runs_here(isa, "GIN_KERNELS=");
      return isa;
    }
  throw Error("GIN_KERNELS=" + v + ": allowed are auto, avx512, avx2 and off");
}

/// -1 until first read, then the KernelIsa in use.
std::atomic<int> g_isa{-1};

}  // namespace

KernelIsa kernel_isa() {
  int isa = g_isa.load(std::memory_order_relaxed);
  if (isa < 0) {
    isa = static_cast<int>(isa_from_environment());
    g_isa.store(isa, std::memory_order_relaxed);
  }
  return static_cast<KernelIsa>(isa);
}

ScopedKernelIsa::ScopedKernelIsa(KernelIsa isa) : previous_(kernel_isa()) {
  check_runs_here(isa, "kernel instruction set ");
  g_isa.store(static_cast<int>(isa), std::memory_order_relaxed);
}

ScopedKernelIsa::~ScopedKernelIsa() {
  g_isa.store(static_cast<int>(previous_), std::memory_order_relaxed);
}

bool sgemm_available() { return kernel_isa() != KernelIsa::off; }

// ---------------------------------------------------------------------------------------------
// AVX-512F: tiles of 6 rows x 4 vectors of 16 floats.

namespace avx512 {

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

}  // namespace avx512

// ---------------------------------------------------------------------------------------------
// AVX2 with FMA: tiles of 6 rows x 2 vectors of 8 floats (12 accumulators, 2 rows of B and the
// broadcast of A: 15 of the 16 registers). Masked loads and stores only on a partial last
// vector, which costs more here than AVX-512's masks do.

namespace avx2 {

constexpr int kRows = 6;
constexpr int kVectors = 2;  // 8-float vectors per register tile (16 columns)

template <int R, int V, bool TransA, bool Partial>
__attribute__((target("avx2,fma"), always_inline)) inline void tile(
    int64_t k, const float* a, int64_t lda, const float* b, int64_t ldb, const float* bias,
    float* c, int64_t ldc, const float* add, int64_t ldadd, bool relu, __m256i tail) {
  __m256 acc[R][V];
#pragma GCC unroll 8
  for (int r = 0; r < R; ++r)
#pragma GCC unroll 2
    for (int v = 0; v < V; ++v) acc[r][v] = _mm256_setzero_ps();
  for (int64_t p = 0; p < k; ++p) {
    const float* brow = b + p * ldb;
    __m256 bv[V];
#pragma GCC unroll 2
    for (int v = 0; v < V; ++v)
      bv[v] = Partial && v + 1 == V ? _mm256_maskload_ps(brow + 8 * v, tail)
                                    : _mm256_loadu_ps(brow + 8 * v);
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) {
      const __m256 av = _mm256_broadcast_ss(TransA ? a + p * lda + r : a + r * lda + p);
#pragma GCC unroll 2
      for (int v = 0; v < V; ++v) acc[r][v] = _mm256_fmadd_ps(av, bv[v], acc[r][v]);
    }
  }
#pragma GCC unroll 2
  for (int v = 0; v < V; ++v) {
    const bool masked = Partial && v + 1 == V;
    const __m256 bias_v = bias == nullptr ? _mm256_setzero_ps()
                          : masked        ? _mm256_maskload_ps(bias + 8 * v, tail)
                                          : _mm256_loadu_ps(bias + 8 * v);
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) {
      float* out = c + r * ldc + 8 * v;
      __m256 y = _mm256_add_ps(acc[r][v], bias_v);
      if (add != nullptr) {
        const float* in = add + r * ldadd + 8 * v;
        y = _mm256_add_ps(y, masked ? _mm256_maskload_ps(in, tail) : _mm256_loadu_ps(in));
      }
      if (relu) y = _mm256_max_ps(y, _mm256_setzero_ps());
      if (masked)
        _mm256_maskstore_ps(out, tail, y);
      else
        _mm256_storeu_ps(out, y);
    }
  }
}

template <int V, bool TransA, bool Partial>
__attribute__((target("avx2,fma"))) void column_panel(int64_t m, int64_t k, const float* a,
                                                      int64_t lda, const float* b, int64_t ldb,
                                                      const float* bias, float* c, int64_t ldc,
                                                      const float* add, int64_t ldadd, bool relu,
                                                      __m256i tail) {
  const int64_t row_step = TransA ? 1 : lda;
  int64_t i = 0;
  for (; i + kRows <= m; i += kRows)
    tile<kRows, V, TransA, Partial>(k, a + i * row_step, lda, b, ldb, bias, c + i * ldc, ldc,
                                    add == nullptr ? nullptr : add + i * ldadd, ldadd, relu, tail);
  const float* ai = a + i * row_step;
  float* ci = c + i * ldc;
  const float* addi = add == nullptr ? nullptr : add + i * ldadd;
  switch (m - i) {
    case 5:
      tile<5, V, TransA, Partial>(k, ai, lda, b, ldb, bias, ci, ldc, addi, ldadd, relu, tail);
      break;
    case 4:
      tile<4, V, TransA, Partial>(k, ai, lda, b, ldb, bias, ci, ldc, addi, ldadd, relu, tail);
      break;
    case 3:
      tile<3, V, TransA, Partial>(k, ai, lda, b, ldb, bias, ci, ldc, addi, ldadd, relu, tail);
      break;
    case 2:
      tile<2, V, TransA, Partial>(k, ai, lda, b, ldb, bias, ci, ldc, addi, ldadd, relu, tail);
      break;
    case 1:
      tile<1, V, TransA, Partial>(k, ai, lda, b, ldb, bias, ci, ldc, addi, ldadd, relu, tail);
      break;
    default:
      break;
  }
}

template <bool TransA>
__attribute__((target("avx2,fma"))) void product_rows(int64_t m, int64_t n, int64_t k,
                                                      const float* a, int64_t lda, const float* b,
                                                      int64_t ldb, const float* bias, float* c,
                                                      int64_t ldc, const float* add, int64_t ldadd,
                                                      bool relu) {
  for (int64_t j = 0; j < n; j += 8 * kVectors) {
    const int64_t cols = n - j < 8 * kVectors ? n - j : 8 * kVectors;
    const int vectors = static_cast<int>((cols + 7) / 8);
    const int last = static_cast<int>(cols - 8 * (vectors - 1));  // 1..8 columns
    // Lane l of the mask is on (sign bit set) when l < last.
    const __m256i tail =
        _mm256_cmpgt_epi32(_mm256_set1_epi32(last), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    const float* bj = b + j;
    const float* biasj = bias != nullptr ? bias + j : nullptr;
    float* cj = c + j;
    const float* addj = add == nullptr ? nullptr : add + j;
    const bool partial = last != 8;
    if (vectors == 2) {
      if (partial)
        column_panel<2, TransA, true>(m, k, a, lda, bj, ldb, biasj, cj, ldc, addj, ldadd, relu,
                                      tail);
      else
        column_panel<2, TransA, false>(m, k, a, lda, bj, ldb, biasj, cj, ldc, addj, ldadd, relu,
                                       tail);
    } else if (partial) {
      column_panel<1, TransA, true>(m, k, a, lda, bj, ldb, biasj, cj, ldc, addj, ldadd, relu, tail);
    } else {
      column_panel<1, TransA, false>(m, k, a, lda, bj, ldb, biasj, cj, ldc, addj, ldadd, relu,
                                     tail);
    }
  }
}

template <bool TransA>
__attribute__((target("avx2,fma"))) void product(int64_t m, int64_t n, int64_t k, const float* a,
                                                 int64_t lda, const float* b, int64_t ldb,
                                                 const float* bias, float* c, int64_t ldc,
                                                 const float* add, int64_t ldadd, bool relu) {
  // Blocks of rows whose A (about 64 KB) stays in cache while every column panel passes over
  // them: with 16-column panels, a wide N would otherwise stream all of A once per panel.
  const int64_t row_block =
      std::max<int64_t>(kRows, 16384 / std::max<int64_t>(1, k) / kRows * kRows);
  const int64_t row_step = TransA ? 1 : lda;
  for (int64_t i0 = 0; i0 < m; i0 += row_block) {
    const int64_t rows = std::min(row_block, m - i0);
    product_rows<TransA>(rows, n, k, a + i0 * row_step, lda, b, ldb, bias, c + i0 * ldc, ldc,
                         add == nullptr ? nullptr : add + i0 * ldadd, ldadd, relu);
  }
}

}  // namespace avx2

// ---------------------------------------------------------------------------------------------

namespace {
/// The product in the instruction set kernel_isa() names.
template <bool TransA>
void product(int64_t m, int64_t n, int64_t k, const float* a, int64_t lda, const float* b,
             int64_t ldb, const float* bias, float* c, int64_t ldc, const float* add, int64_t ldadd,
             bool relu) {
  switch (kernel_isa()) {
    case KernelIsa::avx512:
      avx512::product<TransA>(m, n, k, a, lda, b, ldb, bias, c, ldc, add, ldadd, relu);
      return;
    case KernelIsa::avx2:
      avx2::product<TransA>(m, n, k, a, lda, b, ldb, bias, c, ldc, add, ldadd, relu);
      return;
    default:
      GIN_CHECK(false,
                "sgemm: the product kernels are off (GIN_KERNELS=off or this processor "
                "has neither AVX-512F nor AVX2 with FMA); callers check sgemm_available()");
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

__attribute__((target_clones("avx512f", "arch=haswell", "default"))) void add_column_sums(
    float* __restrict acc, const float* __restrict x, int64_t rows, int64_t n) {
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t j = 0; j < n; ++j) acc[j] += x[r * n + j];
}

}  // namespace gin::modules::detail
