#include <gtest/gtest.h>

#include <cmath>
#include <torch/torch.h>

#include "gin/error.h"
#include "modules/detail/gru_gates.h"
#include "modules/detail/tall_linear.h"

namespace gd = gin::modules::detail;

// The oneDNN path (many rows) and the small path both equal torch::linear, values and gradients.
TEST(TallLinear, EqualsLinearInValuesAndGradients) {
  torch::manual_seed(5);
  for (int64_t rows : {int64_t{7}, gd::kTallLinearMinRows * 3}) {
    const torch::Tensor x = torch::randn({rows, 24}, torch::requires_grad());
    const torch::Tensor w = torch::randn({40, 24}, torch::requires_grad());
    const torch::Tensor b = torch::randn({40}, torch::requires_grad());
    const torch::Tensor probe = torch::randn({rows, 40});
    const torch::Tensor ours = gd::tall_linear(x, w, b);
    ASSERT_EQ(ours.sizes(), (std::vector<int64_t>{rows, 40}));
    EXPECT_TRUE(ours.is_contiguous());
    const auto g_ours = torch::autograd::grad({(ours * probe).sum()}, {x, w, b});
    const torch::Tensor ref = torch::linear(x, w, b);
    const auto g_ref = torch::autograd::grad({(ref * probe).sum()}, {x, w, b});
    EXPECT_LT((ours - ref).abs().max().item<double>(), 1e-4) << rows << " rows";
    for (int i = 0; i < 3; ++i)
      EXPECT_LT((g_ours[i] - g_ref[i]).abs().max().item<double>(),
                1e-5 * std::max(1.0, g_ref[i].abs().max().item<double>()))
          << rows << " rows, gradient " << i;
  }
}

// A transposed (non-contiguous) input and no bias are handled.
TEST(TallLinear, NonContiguousInputWithoutBias) {
  torch::manual_seed(6);
  const int64_t rows = gd::kTallLinearMinRows * 2;
  const torch::Tensor x = torch::randn({16, rows}).t();
  const torch::Tensor w = torch::randn({8, 16});
  torch::NoGradGuard g;
  EXPECT_LT((gd::tall_linear(x, w, torch::Tensor()) - torch::linear(x, w)).abs().max().item<double>(),
            1e-4);
  EXPECT_THROW(gd::tall_linear(torch::zeros({3, 5}), w, torch::Tensor()), gin::Error);
}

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
