#include "algos/hmm.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>

#include "gin/error.h"
#include "gin/features/social_graph.h"

namespace gin::algos {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
constexpr double kLog2Pi = 1.8378770664093454835606594728112;
/// k-means iterations of the initialisation.
constexpr int kInitKMeansIterations = 10;

double log_sum_exp(const Eigen::Ref<const Eigen::VectorXd>& v) {
  const double m = v.maxCoeff();
  if (!std::isfinite(m)) return m;
  return m + std::log((v.array() - m).exp().sum());
}

Eigen::ArrayXXd safe_log(const Eigen::ArrayXXd& p) {
  return p.unaryExpr([](double x) { return x > 0.0 ? std::log(x) : kNegInf; });
}

}  // namespace

GaussianHmm::GaussianHmm(int states, int dim) {
  GIN_CHECK(states >= 1 && dim >= 1,
            "GaussianHmm: states and dim must be at least 1, got " << states << " and " << dim);
  initial_ = Eigen::VectorXd::Constant(states, 1.0 / states);
  transition_ = Eigen::MatrixXd::Constant(states, states, 1.0 / states);
  means_ = Eigen::MatrixXd::Zero(states, dim);
  variances_ = Eigen::MatrixXd::Ones(states, dim);
}

void GaussianHmm::set_parameters(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                                 const Eigen::MatrixXd& means, const Eigen::MatrixXd& variances) {
  const auto k = initial.size();
  GIN_CHECK(k >= 1 && transition.rows() == k && transition.cols() == k && means.rows() == k &&
                variances.rows() == k && variances.cols() == means.cols() && means.cols() >= 1,
            "GaussianHmm::set_parameters: shapes pi [K], A [K, K], means and variances [K, D]");
  constexpr double kSumTolerance = 1e-6;
  GIN_CHECK((initial.array() >= 0.0).all() && std::abs(initial.sum() - 1.0) < kSumTolerance,
            "GaussianHmm: pi must be a distribution");
  for (int i = 0; i < k; ++i)
    GIN_CHECK((transition.row(i).array() >= 0.0).all() &&
                  std::abs(transition.row(i).sum() - 1.0) < kSumTolerance,
              "GaussianHmm: row " << i << " of A must be a distribution");
  GIN_CHECK((variances.array() > 0.0).all(), "GaussianHmm: variances must be positive");
  initial_ = initial;
  transition_ = transition;
  means_ = means;
  variances_ = variances;
}

Eigen::MatrixXd GaussianHmm::log_emissions(const Eigen::MatrixXd& x) const {
  GIN_CHECK_EQ(x.cols(), means_.cols());
  const int k = states();
  Eigen::MatrixXd out(x.rows(), k);
  for (int s = 0; s < k; ++s) {
    const Eigen::RowVectorXd inv = variances_.row(s).cwiseInverse();
    const double norm = -0.5 * (dim() * kLog2Pi + variances_.row(s).array().log().sum());
    const Eigen::MatrixXd d = x.rowwise() - means_.row(s);
    out.col(s) =
        (norm - 0.5 * (d.array().square().rowwise() * inv.array()).rowwise().sum()).matrix();
  }
  return out;
}

double GaussianHmm::forward(const Eigen::MatrixXd& log_b, Eigen::MatrixXd& log_alpha) const {
  const auto t_len = log_b.rows();
  const int k = states();
  const Eigen::MatrixXd log_a = safe_log(transition_.array()).matrix();
  log_alpha.resize(t_len, k);
  log_alpha.row(0) = safe_log(initial_.array()).matrix().transpose() + log_b.row(0);
  Eigen::VectorXd tmp(k);
  for (Eigen::Index t = 1; t < t_len; ++t)
    for (int j = 0; j < k; ++j) {
      tmp = log_alpha.row(t - 1).transpose() + log_a.col(j);
      log_alpha(t, j) = log_sum_exp(tmp) + log_b(t, j);
    }
  return log_sum_exp(log_alpha.row(t_len - 1).transpose());
}

void GaussianHmm::backward(const Eigen::MatrixXd& log_b, Eigen::MatrixXd& log_beta) const {
  const auto t_len = log_b.rows();
  const int k = states();
  const Eigen::MatrixXd log_a = safe_log(transition_.array()).matrix();
  log_beta.setZero(t_len, k);
  Eigen::VectorXd tmp(k);
  for (Eigen::Index t = t_len - 2; t >= 0; --t)
    for (int i = 0; i < k; ++i) {
      tmp =
          log_a.row(i).transpose() + log_b.row(t + 1).transpose() + log_beta.row(t + 1).transpose();
      log_beta(t, i) = log_sum_exp(tmp);
    }
}

double GaussianHmm::log_likelihood(const Eigen::MatrixXd& sequence) const {
  GIN_CHECK(sequence.rows() >= 1, "GaussianHmm: empty sequence");
  Eigen::MatrixXd log_alpha;
  return forward(log_emissions(sequence), log_alpha);
}

Eigen::MatrixXd GaussianHmm::posteriors(const Eigen::MatrixXd& sequence) const {
  GIN_CHECK(sequence.rows() >= 1, "GaussianHmm: empty sequence");
  const Eigen::MatrixXd log_b = log_emissions(sequence);
  Eigen::MatrixXd log_alpha, log_beta;
  const double ll = forward(log_b, log_alpha);
  backward(log_b, log_beta);
  return ((log_alpha + log_beta).array() - ll).exp().matrix();
}

Eigen::VectorXd GaussianHmm::filtered_last(const Eigen::MatrixXd& sequence) const {
  GIN_CHECK(sequence.rows() >= 1, "GaussianHmm: empty sequence");
  Eigen::MatrixXd log_alpha;
  const double ll = forward(log_emissions(sequence), log_alpha);
  return (log_alpha.row(sequence.rows() - 1).transpose().array() - ll).exp().matrix();
}

void GaussianHmm::initialise(const std::vector<Eigen::MatrixXd>& sequences,
                             const GaussianHmmOptions& o) {
  long total = 0;
  for (const auto& s : sequences) total += s.rows();
  Eigen::MatrixXd all(total, means_.cols());
  long row = 0;
  for (const auto& s : sequences) {
    all.middleRows(row, s.rows()) = s;
    row += s.rows();
  }
  const int k = states();
  GIN_CHECK(total >= k, "GaussianHmm::fit: " << total << " frames for " << k << " states");
  // k-means++ seeding, then a few Lloyd iterations.
  std::mt19937_64 rng(o.seed);
  std::uniform_int_distribution<long> pick(0, total - 1);
  means_.row(0) = all.row(pick(rng));
  Eigen::VectorXd d2(total);
  for (int s = 1; s < k; ++s) {
    for (long i = 0; i < total; ++i)
      d2(i) = (means_.topRows(s).rowwise() - all.row(i)).rowwise().squaredNorm().minCoeff();
    std::discrete_distribution<long> weighted(d2.data(), d2.data() + total);
    means_.row(s) = all.row(d2.sum() > 0.0 ? weighted(rng) : pick(rng));
  }
  std::vector<int> label(total, 0);
  for (int it = 0; it < kInitKMeansIterations; ++it) {
    for (long i = 0; i < total; ++i) {
      Eigen::Index best;
      (means_.rowwise() - all.row(i)).rowwise().squaredNorm().minCoeff(&best);
      label[i] = static_cast<int>(best);
    }
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(k, means_.cols());
    Eigen::VectorXd n = Eigen::VectorXd::Zero(k);
    for (long i = 0; i < total; ++i) {
      sum.row(label[i]) += all.row(i);
      n(label[i]) += 1.0;
    }
    for (int s = 0; s < k; ++s)
      if (n(s) > 0.0) means_.row(s) = sum.row(s) / n(s);
  }
  const Eigen::RowVectorXd mean = all.colwise().mean();
  const Eigen::RowVectorXd var =
      ((all.rowwise() - mean).array().square().colwise().sum() / static_cast<double>(total))
          .max(o.min_variance)
          .matrix();
  Eigen::MatrixXd vsum = Eigen::MatrixXd::Zero(k, means_.cols());
  Eigen::VectorXd n = Eigen::VectorXd::Zero(k);
  for (long i = 0; i < total; ++i) {
    vsum.row(label[i]) += (all.row(i) - means_.row(label[i])).array().square().matrix();
    n(label[i]) += 1.0;
  }
  for (int s = 0; s < k; ++s) {
    if (n(s) > 1.0)
      variances_.row(s) = (vsum.row(s) / n(s)).array().max(o.min_variance).matrix();
    else
      variances_.row(s) = var;
  }
  initial_ = Eigen::VectorXd::Constant(k, 1.0 / k);
  // Mostly staying, as a start: 0.5 on the diagonal, the rest spread evenly.
  if (k > 1) {
    transition_ = Eigen::MatrixXd::Constant(k, k, 0.5 / (k - 1));
    transition_.diagonal().setConstant(0.5);
  } else {
    transition_ = Eigen::MatrixXd::Ones(1, 1);
  }
}

HmmFitResult GaussianHmm::fit(const std::vector<Eigen::MatrixXd>& sequences,
                              const GaussianHmmOptions& options) {
  GIN_CHECK(!sequences.empty(), "GaussianHmm::fit: no sequence");
  GIN_CHECK_EQ(options.states, states());
  initialise(sequences, options);
  return refine(sequences, options);
}

HmmFitResult GaussianHmm::refine(const std::vector<Eigen::MatrixXd>& sequences,
                                 const GaussianHmmOptions& options) {
  GIN_CHECK(!sequences.empty(), "GaussianHmm::refine: no sequence");
  const int k = states();
  const auto d = means_.cols();
  HmmFitResult result;
  for (const auto& s : sequences) {
    GIN_CHECK(s.rows() >= 1 && s.cols() == d,
              "GaussianHmm: every sequence must be [T >= 1, " << d << "]");
    result.frames += s.rows();
  }
  double previous = kNegInf;
  for (int it = 0; it <= options.max_iterations; ++it) {
    // E step: expected state occupancies and transitions under the current parameters.
    Eigen::VectorXd pi_sum = Eigen::VectorXd::Zero(k);
    Eigen::MatrixXd xi_sum = Eigen::MatrixXd::Zero(k, k);
    Eigen::VectorXd gamma_sum = Eigen::VectorXd::Zero(k);
    Eigen::MatrixXd x_sum = Eigen::MatrixXd::Zero(k, d);
    Eigen::MatrixXd x2_sum = Eigen::MatrixXd::Zero(k, d);
    const Eigen::MatrixXd log_a = safe_log(transition_.array()).matrix();
    double total = 0.0;
    for (const auto& x : sequences) {
      const Eigen::MatrixXd log_b = log_emissions(x);
      Eigen::MatrixXd log_alpha, log_beta;
      const double ll = forward(log_b, log_alpha);
      backward(log_b, log_beta);
      total += ll;
      const Eigen::MatrixXd gamma = ((log_alpha + log_beta).array() - ll).exp().matrix();  // [T, K]
      pi_sum += gamma.row(0).transpose();
      gamma_sum += gamma.colwise().sum().transpose();
      x_sum += gamma.transpose() * x;
      x2_sum += gamma.transpose() * x.array().square().matrix();
      for (Eigen::Index t = 0; t + 1 < x.rows(); ++t) {
        const Eigen::RowVectorXd next = log_b.row(t + 1) + log_beta.row(t + 1);
        for (int i = 0; i < k; ++i)
          xi_sum.row(i) += ((log_a.row(i) + next).array() + (log_alpha(t, i) - ll)).exp().matrix();
      }
    }
    result.log_likelihood.push_back(total);
    if (!std::isfinite(total)) throw NumericalError("GaussianHmm: non-finite log likelihood");
    const bool small_gain = it > 0 && (total - previous) / result.frames < options.tolerance;
    if (small_gain || it == options.max_iterations) {
      result.converged = small_gain;
      break;
    }
    previous = total;
    // M step (closed form; the variance floor is the constrained maximum per dimension).
    initial_ = pi_sum / pi_sum.sum();
    for (int i = 0; i < k; ++i) {
      const double row = xi_sum.row(i).sum();
      if (row > 0.0) transition_.row(i) = xi_sum.row(i) / row;
    }
    for (int s = 0; s < k; ++s) {
      if (gamma_sum(s) <= 0.0) continue;
      means_.row(s) = x_sum.row(s) / gamma_sum(s);
      variances_.row(s) = (x2_sum.row(s) / gamma_sum(s) - means_.row(s).cwiseAbs2())
                              .array()
                              .max(options.min_variance)
                              .matrix();
    }
    ++result.iterations;
  }
  return result;
}

std::string GaussianHmm::to_text() const {
  std::ostringstream out;
  out << std::setprecision(17);
  out << "gaussian_hmm " << states() << " " << dim() << "\n";
  for (int i = 0; i < states(); ++i) out << initial_(i) << (i + 1 < states() ? " " : "\n");
  auto rows = [&](const Eigen::MatrixXd& m) {
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c) out << m(r, c) << (c + 1 < m.cols() ? " " : "\n");
  };
  rows(transition_);
  rows(means_);
  rows(variances_);
  return out.str();
}

GaussianHmm GaussianHmm::from_text(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string tag;
  int k = 0, d = 0;
  if (!(in >> tag >> k >> d) || tag != "gaussian_hmm" || k < 1 || d < 1)
    throw DataError(source + ": not a gaussian_hmm file");
  Eigen::VectorXd pi(k);
  Eigen::MatrixXd a(k, k), mu(k, d), var(k, d);
  auto read = [&](double& v) {
    if (!(in >> v)) throw DataError(source + ": truncated gaussian_hmm file");
  };
  for (int i = 0; i < k; ++i) read(pi(i));
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) read(a(i, j));
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < d; ++j) read(mu(i, j));
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < d; ++j) read(var(i, j));
  GaussianHmm hmm(k, d);
  try {
    hmm.set_parameters(pi, a, mu, var);
  } catch (const Error& e) {
    throw DataError(source + ": " + e.what());
  }
  return hmm;
}

namespace {

/// The last contiguous run of mask 1 ending at the reference (last history frame) of node n in
/// sample b, as [T, 4] (x, y, vx, vy); zero rows when the node is empty at the reference.
Eigen::MatrixXd node_sequence(const at::TensorAccessor<float, 4>& nodes,
                              const at::TensorAccessor<float, 3>& mask, int64_t b, int64_t n,
                              int64_t history) {
  int64_t first = history;
  while (first > 0 && mask[b][first - 1][n] > 0.f) --first;
  Eigen::MatrixXd seq(history - first, kHmmObservationDim);
  for (int64_t t = first; t < history; ++t) {
    const auto r = t - first;
    seq(r, 0) = nodes[b][features::kChannelX][t][n];
    seq(r, 1) = nodes[b][features::kChannelY][t][n];
    seq(r, 2) = nodes[b][features::kChannelVx][t][n];
    seq(r, 3) = nodes[b][features::kChannelVy][t][n];
  }
  return seq;
}

}  // namespace

std::vector<Eigen::MatrixXd> hmm_sequences(const features::SocialGraphBatch& graph) {
  const torch::Tensor nodes_t = graph.nodes.contiguous();
  const torch::Tensor mask_t = graph.mask.contiguous();
  const auto nodes = nodes_t.accessor<float, 4>();
  const auto mask = mask_t.accessor<float, 3>();
  const int64_t batch = nodes_t.size(0), history = nodes_t.size(2), n_nodes = nodes_t.size(3);
  std::vector<Eigen::MatrixXd> out;
  for (int64_t b = 0; b < batch; ++b)
    for (int64_t n = 0; n < n_nodes; ++n) {
      Eigen::MatrixXd seq = node_sequence(nodes, mask, b, n, history);
      if (seq.rows() > 0) out.push_back(std::move(seq));
    }
  return out;
}

torch::Tensor hmm_context(const GaussianHmm& hmm, const features::SocialGraphBatch& graph,
                          bool one_hot) {
  GIN_CHECK_EQ(hmm.dim(), kHmmObservationDim);
  const torch::Tensor nodes_t = graph.nodes.contiguous();
  const torch::Tensor mask_t = graph.mask.contiguous();
  const auto nodes = nodes_t.accessor<float, 4>();
  const auto mask = mask_t.accessor<float, 3>();
  const int64_t batch = nodes_t.size(0), history = nodes_t.size(2), n_nodes = nodes_t.size(3);
  const int k = hmm.states();
  torch::Tensor out = torch::zeros({batch, n_nodes, k});
  auto o = out.accessor<float, 3>();
  for (int64_t b = 0; b < batch; ++b)
    for (int64_t n = 0; n < n_nodes; ++n) {
      const Eigen::MatrixXd seq = node_sequence(nodes, mask, b, n, history);
      if (seq.rows() == 0) continue;
      const Eigen::VectorXd p = hmm.filtered_last(seq);
      Eigen::Index best;
      p.maxCoeff(&best);
      for (int s = 0; s < k; ++s)
        o[b][n][s] = one_hot ? (s == best ? 1.f : 0.f) : static_cast<float>(p(s));
    }
  return out;
}

}  // namespace gin::algos
