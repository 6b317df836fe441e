#include <gtest/gtest.h>

#include <cmath>
#include <torch/torch.h>

#include <ATen/CPUGeneratorImpl.h>

#include "gin/error.h"
#include "modules/detail/gru_gates.h"
#include "modules/detail/gru_rollout.h"
#include "modules/detail/matmul.h"
#include "modules/detail/random_mask.h"
#include "modules/detail/sgemm.h"

namespace gd = gin::modules::detail;

namespace {
/// The instruction sets of the product kernel this processor runs (none, avx2, or both).
std::vector<gd::KernelIsa> kernel_isas_here() {
  std::vector<gd::KernelIsa> out;
  for (gd::KernelIsa isa : {gd::KernelIsa::avx2, gd::KernelIsa::avx512})
    if (static_cast<int>(isa) <= static_cast<int>(gd::processor_kernel_isa())) out.push_back(isa);
  return out;
}

/// Runs `check` once in every kernel instruction set of kernel_isas_here(), torch seeded with
/// `seed` before each; stops at the first fatal failure.
template <class Check>
void in_every_kernel_isa(std::uint64_t seed, const Check& check) {
  for (gd::KernelIsa isa : kernel_isas_here()) {
    SCOPED_TRACE(gd::kernel_isa_name(isa));
    const gd::ScopedKernelIsa use(isa);
    torch::manual_seed(seed);
    check();
    if (::testing::Test::HasFatalFailure()) return;
  }
}
}  // namespace

// The vectorisable exp of the GRU gates: relative error within 5e-7 of std::exp over the range
// the gates use, clamped outside it.
TEST(GruGates, ExpMatchesStdExp) {
  double worst = 0.0;
  for (float x = -87.0f; x <= 88.0f; x += 0.0137f) {
    const double ref = std::exp(static_cast<double>(x));
    worst = std::max(worst, std::abs(gd::gru_gates_exp(x) - ref) / ref);
  }
  EXPECT_LT(worst, 5e-7);
  EXPECT_EQ(gd::gru_gates_exp(-1000.0f), gd::gru_gates_exp(-87.0f));
  EXPECT_TRUE(std::isfinite(gd::gru_gates_exp(1000.0f)));
  EXPECT_FLOAT_EQ(gd::gru_gates_exp(0.0f), 1.0f);
}

// One gate step equals the GRU cell formula written with torch ops.
TEST(GruGates, MatchTorchCellFormula) {
  torch::manual_seed(7);
  const int64_t batch = 5, hidden = 19;  // odd width: the vector loop's remainder runs too
  const torch::Tensor gx = torch::randn({batch, 3 * hidden}) * 3;
  const torch::Tensor hh = torch::randn({batch, 3 * hidden}) * 3;
  const torch::Tensor b = torch::randn({3 * hidden});
  const torch::Tensor h0 = torch::randn({batch, hidden});
  torch::Tensor h = h0.clone();
  torch::Tensor out = torch::zeros({batch, 2 * hidden});
  gd::gru_gates(gx.data_ptr<float>(), 3 * hidden, hh.data_ptr<float>(), b.data_ptr<float>(),
                h.data_ptr<float>(), batch, hidden, out.data_ptr<float>(), 2 * hidden);
  const auto g = (hh + b).chunk(3, 1);
  const auto x = gx.chunk(3, 1);
  const torch::Tensor r = torch::sigmoid(x[0] + g[0]), z = torch::sigmoid(x[1] + g[1]);
  const torch::Tensor n = torch::tanh(x[2] + r * g[2]);
  const torch::Tensor ref = (1 - z) * n + z * h0;
  EXPECT_LT((h - ref).abs().max().item<double>(), 1e-6);
  EXPECT_TRUE(torch::equal(out.narrow(1, 0, hidden), h));
  EXPECT_EQ(out.narrow(1, hidden, hidden).abs().sum().item<double>(), 0.0);
}

// The product equals torch's, in every instruction set this processor runs, over the tile
// edges of both (rows 1..13; columns 1..130 around the 8- and 16-float vectors and the 16- and
// 64-column panels), the AVX2 form's row blocks (300 rows of K 64 are two), overlapping row
// strides, bias, accumulation and ReLU.
TEST(Sgemm, EqualsTorchProductOverShapesAndOptions) {
  if (kernel_isas_here().empty()) GTEST_SKIP() << "this processor has neither AVX-512F nor AVX2";
  in_every_kernel_isa(7, [] {
    for (int64_t m : {1, 5, 6, 7, 13, 61, 300})
      for (int64_t n : {1, 7, 8, 9, 15, 16, 17, 33, 64, 65, 130, 192})
        for (int64_t k : {1, 10, 64}) {
          const torch::Tensor a = torch::randn({m, k + 3}).narrow(1, 1, k);  // row stride k + 3
          const torch::Tensor b = torch::randn({k, n});
          const torch::Tensor bias = torch::randn({n});
          const torch::Tensor old = torch::randn({m, n});
          for (int variant = 0; variant < 4; ++variant) {
            const bool accumulate = variant & 1, relu = variant & 2;
            torch::Tensor c = old.clone();
            gd::sgemm(m, n, k, a.data_ptr<float>(), a.stride(0), b.data_ptr<float>(), n,
                      variant == 0 ? nullptr : bias.data_ptr<float>(), c.data_ptr<float>(), n,
                      accumulate, relu);
            torch::Tensor ref = torch::mm(a, b);
            if (variant != 0) ref += bias;
            if (accumulate) ref += old;
            if (relu) ref = ref.relu();
            ASSERT_LT((c - ref).abs().max().item<double>(), 1e-4)
                << m << "x" << k << "x" << n << " variant " << variant;
          }
        }
  });
}

// Asking for an instruction set this processor lacks is an error that names it.
TEST(Sgemm, RefusesAnInstructionSetThisProcessorLacks) {
  if (gd::processor_kernel_isa() == gd::KernelIsa::avx512)
    GTEST_SKIP() << "this processor runs every form";
  const gd::KernelIsa before = gd::kernel_isa();
  try {
    const gd::ScopedKernelIsa use(gd::KernelIsa::avx512);
    FAIL() << "avx512 accepted on a processor without it";
  } catch (const gin::Error& e) {
    EXPECT_NE(std::string(e.what()).find("avx512: this processor has"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(gd::kernel_isa(), before);  // unchanged by the refusal
}

// The tensor wrappers: overlapping windows of a padded sequence (rows of a that overlap), and
// the torch fallback when gradients are on give the same values.
TEST(Sgemm, WrappersEqualTorchWithOverlappingWindows) {
  torch::manual_seed(8);
  const int64_t groups = 4, t = 9, c = 8, kt = 3;
  const torch::Tensor padded = torch::randn({groups, t + kt - 1, c});
  const torch::Tensor windows = padded.as_strided({groups, t, kt * c}, {(t + kt - 1) * c, c, 1});
  const torch::Tensor w = torch::randn({kt * c, 5});
  const torch::Tensor bias = torch::randn({5});
  const torch::Tensor ref = (torch::matmul(windows.contiguous(), w) + bias).relu();
  torch::Tensor out = torch::empty({groups, t, 5});
  {
    torch::NoGradGuard no_grad;
    EXPECT_EQ(gd::kernels_available(padded), gd::sgemm_available());
    for (int64_t g = 0; g < groups; ++g) gd::matmul_into(out[g], windows[g], w, bias, false, true);
    EXPECT_LT((out - ref).abs().max().item<double>(), 1e-5);
    const torch::Tensor rows = gd::matmul(windows[1], w, bias, true);
    EXPECT_LT((rows - ref[1]).abs().max().item<double>(), 1e-5);
  }
  // grad mode on: the torch path
  out.zero_();
  for (int64_t g = 0; g < groups; ++g) gd::matmul_into(out[g], windows[g], w, bias, false, true);
  EXPECT_LT((out - ref).abs().max().item<double>(), 1e-5);
  EXPECT_THROW(gd::matmul(torch::zeros({3, 4}), torch::zeros({5, 2}), torch::Tensor()), gin::Error);
}

// The transposed-A form (weight gradients): a reduction over K rows, across its cache chunks.
TEST(Sgemm, TransposedFormEqualsTorchOverLongReductions) {
  if (kernel_isas_here().empty()) GTEST_SKIP() << "this processor has neither AVX-512F nor AVX2";
  in_every_kernel_isa(9, [] {
    for (int64_t k : {1, 255, 256, 257, 1000})
      for (int64_t m : {5, 64, 192})
        for (int64_t n : {7, 64, 192}) {
          const torch::Tensor a = torch::randn({k, m + 2}).narrow(1, 0, m);  // [K, M], lda M + 2
          const torch::Tensor b = torch::randn({k, n});
          const torch::Tensor old = torch::randn({m, n});
          for (bool accumulate : {false, true}) {
            torch::Tensor c = old.clone();
            gd::sgemm_tn(m, n, k, a.data_ptr<float>(), a.stride(0), b.data_ptr<float>(), n,
                         c.data_ptr<float>(), n, accumulate);
            torch::Tensor ref = torch::mm(a.t(), b);
            if (accumulate) ref += old;
            ASSERT_LT((c - ref).abs().max().item<double>(), 1e-3 * std::sqrt(double(k)))
                << k << " rows, " << m << "x" << n << (accumulate ? " accumulated" : "");
          }
        }
  });
}

// The encoders' training GRU (detail::gru_rollout_final_states, one autograd node over every
// layer and step) equals torch::nn::GRU in its final states and in the gradients of every
// parameter, the input and h0: hidden sizes off and on the vector width, with and without h0,
// 7 rows (one block) and 110 rows (three blocks of 48 over the threads).
TEST(TrainingGru, EqualsTorchGruInValuesAndGradients) {
  torch::manual_seed(10);
  for (int64_t hidden : {12, 64}) {
    for (int64_t rows : {7, 110}) {
      torch::nn::GRU gru(torch::nn::GRUOptions(5, hidden).num_layers(2).batch_first(true));
      const torch::Tensor x = torch::randn({rows, 6, 5}, torch::requires_grad());
      const torch::Tensor h0 = torch::randn({2, rows, hidden}, torch::requires_grad());
      if (!gd::gru_kernel_supports(*gru, x)) GTEST_SKIP() << "kernels off: torch's GRU is used";
      for (bool with_h0 : {true, false}) {
        const torch::Tensor hn =
            gd::gru_rollout_final_states(*gru, x, with_h0 ? h0 : torch::Tensor());
        const torch::Tensor ref_hn = std::get<1>(with_h0 ? gru->forward(x, h0) : gru->forward(x));
        ASSERT_EQ(hn.sizes(), ref_hn.sizes());
        EXPECT_LT((hn - ref_hn).abs().max().item<double>(), 1e-5);
        const torch::Tensor probe = torch::randn(hn.sizes());
        std::vector<torch::Tensor> wrt = gru->parameters();
        wrt.push_back(x);
        if (with_h0) wrt.push_back(h0);
        const auto g = torch::autograd::grad({(hn * probe).sum()}, wrt);
        const auto g_ref = torch::autograd::grad({(ref_hn * probe).sum()}, wrt);
        for (size_t i = 0; i < wrt.size(); ++i) {
          EXPECT_GT(g_ref[i].abs().max().item<double>(), 0.0) << "gradient " << i;
          EXPECT_LT((g[i] - g_ref[i]).abs().max().item<double>(),
                    1e-5 * std::max(1.0, g_ref[i].abs().max().item<double>()))
              << "hidden " << hidden << ", rows " << rows << ", gradient " << i
              << (with_h0 ? " with h0" : "");
        }
      }
    }
  }
}

// detail::linear equals torch::linear in values and gradients, with and without bias, on 3-D
// inputs and a non-contiguous one.
TEST(Sgemm, LinearEqualsTorchLinearInValuesAndGradients) {
  torch::manual_seed(11);
  for (bool with_bias : {true, false}) {
    const torch::Tensor x = torch::randn({4, 9, 13}, torch::requires_grad());
    const torch::Tensor w = torch::randn({70, 13}, torch::requires_grad());
    const torch::Tensor b = torch::randn({70}, torch::requires_grad());
    const torch::Tensor bias = with_bias ? b : torch::Tensor();
    const torch::Tensor probe = torch::randn({4, 9, 70});
    const torch::Tensor ours = gd::linear(x, w, bias), ref = torch::linear(x, w, bias);
    ASSERT_EQ(ours.sizes(), ref.sizes());
    EXPECT_LT((ours - ref).abs().max().item<double>(), 1e-4);
    std::vector<torch::Tensor> wrt{x, w};
    if (with_bias) wrt.push_back(b);
    const auto g = torch::autograd::grad({(ours * probe).sum()}, wrt);
    const auto g_ref = torch::autograd::grad({(ref * probe).sum()}, wrt);
    for (size_t i = 0; i < wrt.size(); ++i)
      EXPECT_LT((g[i] - g_ref[i]).abs().max().item<double>(), 1e-4) << "gradient " << i;
  }
  torch::NoGradGuard no_grad;
  const torch::Tensor xt = torch::randn({13, 20}).t();  // [20, 13], column stride 20
  const torch::Tensor w = torch::randn({5, 13});
  EXPECT_LT((gd::linear(xt, w, torch::Tensor()) - torch::linear(xt, w)).abs().max().item<double>(),
            1e-4);
}

// Masks keep the asked fraction, repeat for a repeated generator state, differ between draws,
// and do not depend on the thread count.
TEST(BernoulliMask, FractionReproducibilityAndThreads) {
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(42);
  const torch::Tensor a = gd::bernoulli_mask({1000, 1000}, 0.3, 2.0, gen, torch::TensorOptions());
  EXPECT_NEAR(a.mean().item<double>() / 2.0, 0.3, 0.003);
  EXPECT_TRUE(((a == 0) | (a == 2)).all().item<bool>());
  const torch::Tensor b = gd::bernoulli_mask({1000, 1000}, 0.3, 2.0, gen, torch::TensorOptions());
  EXPECT_FALSE(torch::equal(a, b));
  const int threads = at::get_num_threads();
  for (int t : {1, 2}) {
    at::set_num_threads(t);
    at::Generator again = at::make_generator<at::CPUGeneratorImpl>(42);
    EXPECT_TRUE(
        torch::equal(a, gd::bernoulli_mask({1000, 1000}, 0.3, 2.0, again, torch::TensorOptions())))
        << t << " threads";
  }
  at::set_num_threads(threads);
  EXPECT_EQ(gd::bernoulli_mask({5}, 0.0, 1.0, gen, torch::TensorOptions()).sum().item<double>(), 0);
  EXPECT_EQ(gd::bernoulli_mask({5}, 1.0, 1.0, gen, torch::TensorOptions()).sum().item<double>(), 5);
  EXPECT_THROW(gd::bernoulli_mask({5}, 1.5, 1.0, gen, torch::TensorOptions()), gin::Error);
}
