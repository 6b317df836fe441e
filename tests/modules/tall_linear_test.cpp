#include <gtest/gtest.h>
#include <torch/torch.h>

#include "gin/error.h"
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
