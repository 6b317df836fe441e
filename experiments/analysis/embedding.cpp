// t-SNE and k-means: see embedding.h.
#include "experiments/analysis/embedding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "gin/error.h"

namespace gin::experiments {

// ---------------------------------------------------------------------------------------------
// t-SNE

namespace {

Eigen::MatrixXd squared_distances(const Eigen::MatrixXd& x) {
  const Eigen::VectorXd norms = x.rowwise().squaredNorm();
  Eigen::MatrixXd d = (-2.0 * x * x.transpose()).colwise() + norms;
  d.rowwise() += norms.transpose();
  return d.cwiseMax(0.0);
}

double kl_divergence(const Eigen::MatrixXd& p, const Eigen::MatrixXd& q) {
  double kl = 0.0;
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    for (Eigen::Index j = 0; j < p.cols(); ++j)
      if (p(i, j) > 1e-12) kl += p(i, j) * std::log(p(i, j) / std::max(q(i, j), 1e-12));
  return kl;
}

}  // namespace

Eigen::MatrixXd conditional_affinities(const Eigen::MatrixXd& x, double perplexity) {
  const Eigen::Index n = x.rows();
  GIN_CHECK(n >= 2, "t-SNE needs at least two points");
  GIN_CHECK(perplexity > 1.0 && perplexity < n, "perplexity must be in (1, n)");
  const Eigen::MatrixXd d = squared_distances(x);
  const double target = std::log(perplexity);  // entropy in nats
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd row(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    double beta = 1.0, lo = 0.0, hi = std::numeric_limits<double>::infinity();
    // Distances relative to the nearest neighbour keep exp() away from underflow.
    double nearest = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i) nearest = std::min(nearest, d(i, j));
    for (int iter = 0; iter < 200; ++iter) {
      double sum = 0.0, weighted = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        row(j) = j == i ? 0.0 : std::exp(-beta * (d(i, j) - nearest));
        sum += row(j);
        weighted += row(j) * (d(i, j) - nearest);
      }
      const double entropy = std::log(sum) + beta * weighted / sum;
      if (std::abs(entropy - target) < 1e-5) break;
      if (entropy > target) {  // too flat: narrower Gaussian
        lo = beta;
        beta = std::isinf(hi) ? beta * 2.0 : 0.5 * (beta + hi);
      } else {
        hi = beta;
        beta = 0.5 * (beta + lo);
      }
    }
    p.row(i) = row.transpose() / row.sum();
  }
  return p;
}

TsneResult tsne(const Eigen::MatrixXd& x, const TsneOptions& o) {
  const Eigen::Index n = x.rows();
  GIN_CHECK(n >= 4, "t-SNE needs at least four points");
  GIN_CHECK(o.iterations > 0 && o.learning_rate >= 0 && o.kl_every > 0,
            "t-SNE options out of range");
  const double learning_rate = o.learning_rate > 0
                                   ? o.learning_rate
                                   : std::max(n / std::max(o.exaggeration, 1.0) / 4.0, 50.0);
  TsneResult result;
  result.perplexity = std::min(o.perplexity, (n - 1) / 3.0);
  result.perplexity = std::max(result.perplexity, 1.5);
  const Eigen::MatrixXd conditional = conditional_affinities(x, result.perplexity);
  Eigen::MatrixXd p = (conditional + conditional.transpose()) / (2.0 * n);
  p = p.cwiseMax(1e-12);
  p.diagonal().setZero();

  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1e-4);
  Eigen::MatrixXd y(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) y(i, 0) = normal(rng), y(i, 1) = normal(rng);
  Eigen::MatrixXd update = Eigen::MatrixXd::Zero(n, 2), gains = Eigen::MatrixXd::Ones(n, 2);
  Eigen::MatrixXd num(n, n), q(n, n), grad(n, 2);
  for (int iter = 0; iter < o.iterations; ++iter) {
    const bool exaggerate = iter < o.exaggeration_iterations;
    const double momentum = iter < o.exaggeration_iterations ? 0.5 : 0.8;
    num = (1.0 + squared_distances(y).array()).inverse().matrix();
    num.diagonal().setZero();
    q = (num / num.sum()).cwiseMax(1e-12);
    const Eigen::MatrixXd pq =
        ((exaggerate ? o.exaggeration : 1.0) * p - q).cwiseProduct(num);  // [n, n]
    // dC/dy_i = 4 sum_j (p_ij - q_ij) (1 + |y_i - y_j|^2)^-1 (y_i - y_j)
    grad = 4.0 * (pq.rowwise().sum().asDiagonal() * y - pq * y);
    for (Eigen::Index i = 0; i < n; ++i)
      for (int c = 0; c < 2; ++c) {
        const bool same_sign = (grad(i, c) > 0) == (update(i, c) > 0);
        gains(i, c) = std::max(0.01, same_sign ? gains(i, c) * 0.8 : gains(i, c) + 0.2);
      }
    update = momentum * update - learning_rate * gains.cwiseProduct(grad);
    y += update;
    y.rowwise() -= y.colwise().mean();
    if ((iter + 1) % o.kl_every == 0 || iter + 1 == o.iterations) {
      num = (1.0 + squared_distances(y).array()).inverse().matrix();
      num.diagonal().setZero();
      q = num / num.sum();
      result.kl_iterations.push_back(iter + 1);
      result.kl.push_back(kl_divergence(p, q));
    }
  }
  result.embedding = y;
  return result;
}

KMeansResult kmeans(const Eigen::MatrixXd& points, int k, std::uint64_t seed, int restarts) {
  const Eigen::Index n = points.rows();
  GIN_CHECK(k >= 1 && k <= n, "k-means: need 1 <= k <= number of points");
  std::mt19937_64 rng(seed);
  KMeansResult best;
  best.inertia = std::numeric_limits<double>::infinity();
  for (int r = 0; r < std::max(1, restarts); ++r) {
    // k-means++ seeding.
    Eigen::MatrixXd centres(k, points.cols());
    std::uniform_int_distribution<Eigen::Index> pick(0, n - 1);
    centres.row(0) = points.row(pick(rng));
    Eigen::VectorXd nearest = (points.rowwise() - centres.row(0)).rowwise().squaredNorm();
    for (int c = 1; c < k; ++c) {
      std::discrete_distribution<Eigen::Index> weighted(nearest.data(), nearest.data() + n);
      centres.row(c) = points.row(nearest.sum() > 0 ? weighted(rng) : pick(rng));
      nearest = nearest.cwiseMin((points.rowwise() - centres.row(c)).rowwise().squaredNorm());
    }
    std::vector<int> labels(n, -1);
    double inertia = 0.0;
    for (int iter = 0; iter < 300; ++iter) {
      bool changed = false;
      inertia = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) {
        Eigen::Index c;
        inertia += (centres.rowwise() - points.row(i)).rowwise().squaredNorm().minCoeff(&c);
        if (labels[i] != c) changed = true;
        labels[i] = static_cast<int>(c);
      }
      if (!changed) break;
      Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(k, points.cols());
      std::vector<int> counts(k, 0);
      for (Eigen::Index i = 0; i < n; ++i) {
        sums.row(labels[i]) += points.row(i);
        counts[labels[i]] += 1;
      }
      for (int c = 0; c < k; ++c)
        if (counts[c] > 0) centres.row(c) = sums.row(c) / counts[c];
    }
    if (inertia < best.inertia) {
      best.inertia = inertia;
      best.labels = labels;
      best.centres = centres;
    }
  }
  // Number the clusters by decreasing size (ties by the old number).
  std::vector<int> counts(k, 0);
  for (int l : best.labels) counts[l] += 1;
  std::vector<int> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return counts[a] > counts[b]; });
  std::vector<int> rename(k);
  Eigen::MatrixXd centres(k, points.cols());
  for (int i = 0; i < k; ++i) {
    rename[order[i]] = i;
    centres.row(i) = best.centres.row(order[i]);
  }
  for (int& l : best.labels) l = rename[l];
  best.centres = centres;
  return best;
}

}  // namespace gin::experiments
