#pragma once
/// Embedding and clustering for pictures of learned contexts (`gin tsne`, the paper's Fig. 7).
///
/// No Debian package offers t-SNE for C++, so this is a small exact t-SNE (van der Maaten and
/// Hinton 2008): Gaussian conditional affinities calibrated to a perplexity by bisection,
/// symmetrised; Student-t similarities in 2-D; gradient descent with momentum, per-parameter
/// gains and early exaggeration. O(n^2) memory and time per iteration: meant for a few thousand
/// points. k-means (k-means++ seeding, Lloyd iterations) clusters the embedding.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace gin::experiments {

struct TsneOptions {
  double perplexity = 30.0;  ///< effective neighbours; clamped to (n - 1) / 3
  int iterations = 1000;
  int exaggeration_iterations = 250;  ///< P is multiplied by `exaggeration` for these
  double exaggeration = 12.0;
  double learning_rate = 0.0;  ///< 0: max(n / exaggeration / 4, 50) (scikit-learn's "auto")
  int kl_every = 50;           ///< record KL(P || Q) every this many iterations
  std::uint64_t seed = 1;      ///< initial embedding N(0, 1e-4 I)
};

struct TsneResult {
  Eigen::MatrixXd embedding;       ///< [n, 2]
  std::vector<int> kl_iterations;  ///< when each KL value was taken
  std::vector<double> kl;          ///< KL(P || Q) with the un-exaggerated P
  double perplexity = 0.0;         ///< the perplexity used (after clamping)
};

/// Row-conditional affinities P_{j|i} [n, n] (rows sum to 1, zero diagonal) of the rows of `x`
/// [n, d], each row's Gaussian width set so that its perplexity 2^H is `perplexity` (to 1e-5
/// in entropy).
Eigen::MatrixXd conditional_affinities(const Eigen::MatrixXd& x, double perplexity);

/// Embeds the rows of `x` [n, d] (n >= 4) in 2-D. Deterministic for a given seed.
TsneResult tsne(const Eigen::MatrixXd& x, const TsneOptions& options);

struct KMeansResult {
  std::vector<int> labels;  ///< [n] in 0..k-1, clusters numbered by decreasing size
  Eigen::MatrixXd centres;  ///< [k, d]
  double inertia = 0.0;     ///< sum of squared distances to the centres
};

/// k-means (k-means++ seeding, Lloyd iterations), best of `restarts` seeded runs.
KMeansResult kmeans(const Eigen::MatrixXd& points, int k, std::uint64_t seed, int restarts = 8);

}  // namespace gin::experiments
