#pragma once
/// Gaussian hidden Markov model (diagonal covariances) fitted by Baum-Welch in log space, and
/// the HMM social context of the paper's Table III ablation: the filtered state posterior of
/// each node's history.
///
/// Model: K hidden states, initial distribution pi [K], transitions A [K, K] (rows sum to 1),
/// emission N(mu_k, diag(var_k)) in D dimensions. Every forward/backward quantity is a log
/// probability combined with log-sum-exp, so long sequences do not underflow.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <torch/types.h>

namespace gin::features {
struct SocialGraphBatch;
}

namespace gin::algos {

struct GaussianHmmOptions {
  int states = 3;              ///< K (the paper: 3; the reference code: 5)
  int max_iterations = 100;    ///< most Baum-Welch iterations
  double tolerance = 1e-4;     ///< stop when log likelihood per frame gains less than this
  double min_variance = 1e-4;  ///< floor of every emission variance
  std::uint64_t seed = 1;      ///< initialisation (k-means on seeded picks)
};

struct HmmFitResult {
  /// Total log likelihood of the data under the parameters of each iteration (before its
  /// M step), then the final one: EM makes this sequence non-decreasing.
  std::vector<double> log_likelihood;
  int iterations = 0;
  bool converged = false;
  long frames = 0;  ///< observations fitted on
};

class GaussianHmm {
 public:
  /// A model with uniform pi and A, zero means and unit variances.
  GaussianHmm(int states, int dim);

  /// Sets the parameters (checked: shapes, probabilities, positive variances).
  void set_parameters(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                      const Eigen::MatrixXd& means, const Eigen::MatrixXd& variances);

  /// Baum-Welch on sequences, each [T_i, D] (T_i >= 1). Initialises from the data first.
  HmmFitResult fit(const std::vector<Eigen::MatrixXd>& sequences,
                   const GaussianHmmOptions& options);
  /// Baum-Welch from the current parameters (no initialisation).
  HmmFitResult refine(const std::vector<Eigen::MatrixXd>& sequences,
                      const GaussianHmmOptions& options);

  /// log p(sequence) [T, D].
  double log_likelihood(const Eigen::MatrixXd& sequence) const;
  /// Smoothed posteriors p(state_t | whole sequence) [T, K].
  Eigen::MatrixXd posteriors(const Eigen::MatrixXd& sequence) const;
  /// Filtered posterior of the last frame p(state_T | x_1..T) [K] (what an online encoder sees).
  Eigen::VectorXd filtered_last(const Eigen::MatrixXd& sequence) const;

  int states() const { return static_cast<int>(initial_.size()); }
  int dim() const { return static_cast<int>(means_.cols()); }
  const Eigen::VectorXd& initial() const { return initial_; }
  const Eigen::MatrixXd& transition() const { return transition_; }
  const Eigen::MatrixXd& means() const { return means_; }          ///< [K, D]
  const Eigen::MatrixXd& variances() const { return variances_; }  ///< [K, D]

  /// Plain-text form (one header line, then pi, A, means, variances, full precision).
  std::string to_text() const;
  /// Parses to_text(); throws gin::DataError naming `source` on malformed input.
  static GaussianHmm from_text(const std::string& text, const std::string& source);

 private:
  /// log N(x_t | mu_k, var_k) [T, K].
  Eigen::MatrixXd log_emissions(const Eigen::MatrixXd& sequence) const;
  /// log alpha [T, K]; returns log p(sequence).
  double forward(const Eigen::MatrixXd& log_b, Eigen::MatrixXd& log_alpha) const;
  void backward(const Eigen::MatrixXd& log_b, Eigen::MatrixXd& log_beta) const;
  void initialise(const std::vector<Eigen::MatrixXd>& sequences, const GaussianHmmOptions& o);

  Eigen::VectorXd initial_;
  Eigen::MatrixXd transition_;
  Eigen::MatrixXd means_;
  Eigen::MatrixXd variances_;
};

/// Channels of a node that the HMM observes: x, y, vx, vy (ego frame at the reference).
constexpr int kHmmObservationDim = 4;

/// The observation sequences of a graph batch: for each sample and filled node, its history
/// frames with mask 1 (the last contiguous run ending at the reference), as [T, 4] rows.
std::vector<Eigen::MatrixXd> hmm_sequences(const features::SocialGraphBatch& graph);

/// HMM social context [B, N, K]: the filtered last-frame posterior of each filled node's
/// history (the last contiguous run of mask 1 ending at the reference); zero rows for empty
/// slots. `one_hot` replaces each posterior by the indicator of its most likely state.
torch::Tensor hmm_context(const GaussianHmm& hmm, const features::SocialGraphBatch& graph,
                          bool one_hot = false);

}  // namespace gin::algos
