// t-SNE and k-means (experiments/analysis/embedding.h): the perplexity calibration, separated
// clusters staying apart with KL(P || Q) falling, determinism, k-means on blobs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "experiments/analysis/embedding.h"

namespace {

using namespace gin::experiments;

/// Three Gaussian blobs in 10-D, `per` points each, centres 12 apart, unit spread.
Eigen::MatrixXd blobs(int per, std::vector<int>* labels, std::uint64_t seed = 7) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd x(3 * per, 10);
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < per; ++i) {
      for (int d = 0; d < 10; ++d) x(c * per + i, d) = normal(rng) + (d == c ? 12.0 : 0.0);
      labels->push_back(c);
    }
  return x;
}

TEST(Tsne, ConditionalAffinitiesHaveThePerplexityAsked) {
  std::vector<int> labels;
  const Eigen::MatrixXd x = blobs(20, &labels);
  for (double perplexity : {5.0, 15.0}) {
    const Eigen::MatrixXd p = conditional_affinities(x, perplexity);
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      EXPECT_NEAR(p.row(i).sum(), 1.0, 1e-9);
      EXPECT_EQ(p(i, i), 0.0);
      double entropy = 0.0;
      for (Eigen::Index j = 0; j < p.cols(); ++j)
        if (p(i, j) > 0) entropy -= p(i, j) * std::log(p(i, j));
      EXPECT_NEAR(std::exp(entropy), perplexity, perplexity * 1e-3) << "row " << i;
    }
  }
}

TEST(Tsne, SeparatedClustersStaySeparatedAndKlDecreases) {
  std::vector<int> labels;
  const Eigen::MatrixXd x = blobs(30, &labels);
  TsneOptions o;
  o.perplexity = 10;
  o.iterations = 600;
  o.seed = 3;
  const auto r = tsne(x, o);
  ASSERT_EQ(r.embedding.rows(), 90);
  ASSERT_EQ(r.embedding.cols(), 2);
  // Every point's nearest neighbour in the embedding is from its own blob.
  int agree = 0;
  for (Eigen::Index i = 0; i < 90; ++i) {
    Eigen::Index best = -1;
    double d_best = INFINITY;
    for (Eigen::Index j = 0; j < 90; ++j) {
      if (j == i) continue;
      const double d = (r.embedding.row(i) - r.embedding.row(j)).squaredNorm();
      if (d < d_best) d_best = d, best = j;
    }
    agree += labels[i] == labels[best];
  }
  EXPECT_EQ(agree, 90);
  // Blob centres in 2-D are far apart compared with the blobs' spread.
  Eigen::MatrixXd centre = Eigen::MatrixXd::Zero(3, 2);
  for (int i = 0; i < 90; ++i) centre.row(labels[i]) += r.embedding.row(i) / 30.0;
  double spread = 0.0;
  for (int i = 0; i < 90; ++i)
    spread = std::max(spread, (r.embedding.row(i) - centre.row(labels[i])).norm());
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) EXPECT_GT((centre.row(a) - centre.row(b)).norm(), 1.5 * spread);
  // KL(P || Q) after the early exaggeration ends (iteration 250) goes down to the end.
  ASSERT_GE(r.kl.size(), 6u);
  std::size_t after = 0;
  while (r.kl_iterations[after] < 300) ++after;
  EXPECT_LT(r.kl.back(), r.kl[after]);
  EXPECT_LT(r.kl.back(), r.kl.front());
  EXPECT_LT(r.kl.back(), 1.0);
  // Deterministic for a seed.
  const auto again = tsne(x, o);
  EXPECT_TRUE(again.embedding.isApprox(r.embedding));
}

TEST(Tsne, KMeansRecoversBlobsAndNumbersThemBySize) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 0.5);
  const std::vector<std::pair<int, Eigen::Vector2d>> spec = {
      {10, {0, 10}}, {50, {10, 0}}, {30, {-10, -5}}};
  Eigen::MatrixXd x(90, 2);
  std::vector<int> truth;
  int row = 0;
  for (std::size_t c = 0; c < spec.size(); ++c)
    for (int i = 0; i < spec[c].first; ++i, ++row) {
      x(row, 0) = spec[c].second.x() + normal(rng);
      x(row, 1) = spec[c].second.y() + normal(rng);
      truth.push_back(static_cast<int>(c));
    }
  const auto r = kmeans(x, 3, 11);
  // Sizes 50, 30, 10 -> clusters 0, 1, 2: blob 1 -> 0, blob 2 -> 1, blob 0 -> 2.
  const int expected[] = {2, 0, 1};
  for (int i = 0; i < 90; ++i) ASSERT_EQ(r.labels[i], expected[truth[i]]) << "point " << i;
  EXPECT_NEAR(r.centres(0, 0), 10.0, 0.3);
  EXPECT_LT(r.inertia, 90 * 4 * 0.25);
}

}  // namespace
