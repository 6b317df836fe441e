#pragma once
// Checks shared by the module tests: gradients reach every parameter, clone() gives equal
// values in distinct storage.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>

namespace gin::modules::testing {

/// Every parameter of `module` has a defined, finite, not-all-zero gradient after `loss.backward()`.
inline void expect_gradients_everywhere(torch::nn::Module& module, const torch::Tensor& loss) {
  module.zero_grad();
  loss.backward();
  for (const auto& item : module.named_parameters()) {
    const torch::Tensor& g = item.value().grad();
    ASSERT_TRUE(g.defined()) << "no gradient reached " << item.key();
    EXPECT_TRUE(torch::isfinite(g).all().item<bool>()) << item.key();
    EXPECT_GT(g.abs().sum().item<double>(), 0.0) << "zero gradient at " << item.key();
  }
}

/// clone() has the same parameter names and values, each in its own storage.
inline void expect_clone_equal_and_distinct(const torch::nn::Module& original,
                                            const torch::nn::Module& copy) {
  const auto a = original.named_parameters();
  const auto b = copy.named_parameters();
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 0u);
  for (const auto& item : a) {
    const torch::Tensor* other = b.find(item.key());
    ASSERT_NE(other, nullptr) << item.key();
    EXPECT_TRUE(torch::equal(item.value(), *other)) << item.key();
    EXPECT_NE(item.value().data_ptr(), other->data_ptr()) << item.key() << " shares storage";
  }
}

/// Random column-normalised, symmetric, non-negative hop matrices [B, K, N, N].
inline torch::Tensor random_adjacency(int64_t b, int64_t k, int64_t n) {
  torch::Tensor a = torch::rand({b, k, n, n});
  a = a + a.transpose(2, 3);
  return a / a.sum(2, true);
}

/// Applies the same node permutation to adjacency rows and columns.
inline torch::Tensor permute_adjacency(const torch::Tensor& a, const torch::Tensor& perm) {
  return a.index_select(2, perm).index_select(3, perm);
}

inline double max_abs(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

}  // namespace gin::modules::testing
