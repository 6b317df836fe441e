// Gaussian HMM: likelihood against brute-force enumeration, posteriors, parameter recovery on
// a synthetic 3-state HMM, monotone Baum-Welch, log-space stability, text round trip, and the
// HMM social context of a graph batch.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "algos/agent.h"
#include "algos/hmm.h"
#include "algos/wcsac.h"
#include "gin/config.h"
#include "gin/io/atomic_file.h"
#include "gin/error.h"
#include "gin/features/social_graph.h"
#include "test_configs.h"

namespace {

using gin::algos::GaussianHmm;
using gin::algos::GaussianHmmOptions;

struct TrueHmm {
  Eigen::VectorXd pi{3};
  Eigen::MatrixXd a{3, 3};
  Eigen::MatrixXd mu{3, 2};
  Eigen::MatrixXd var{3, 2};
  TrueHmm() {
    pi << 0.5, 0.3, 0.2;
    a << 0.80, 0.10, 0.10,  //
        0.20, 0.70, 0.10,   //
        0.15, 0.15, 0.70;
    mu << 0.0, 0.0,  //
        4.0, 0.0,    //
        0.0, 4.0;
    var << 1.0, 0.5,  //
        0.25, 0.8,    //
        0.6, 0.3;
  }
};

/// Independent sampler (std::discrete_distribution and std::normal_distribution).
std::vector<Eigen::MatrixXd> sample(const TrueHmm& h, int sequences, int length,
                                    std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto draw = [&](const Eigen::VectorXd& p) {
    std::discrete_distribution<int> d(p.data(), p.data() + p.size());
    return d(rng);
  };
  std::vector<Eigen::MatrixXd> out;
  for (int s = 0; s < sequences; ++s) {
    Eigen::MatrixXd x(length, 2);
    int state = draw(h.pi);
    for (int t = 0; t < length; ++t) {
      if (t > 0) state = draw(h.a.row(state).transpose());
      for (int d = 0; d < 2; ++d)
        x(t, d) = h.mu(state, d) + std::sqrt(h.var(state, d)) * normal(rng);
    }
    out.push_back(x);
  }
  return out;
}

double log_normal(double x, double mu, double var) {
  return -0.5 * (std::log(2.0 * M_PI * var) + (x - mu) * (x - mu) / var);
}

TEST(GaussianHmm, LikelihoodAndPosteriorsMatchBruteForceEnumeration) {
  TrueHmm h;
  GaussianHmm hmm(3, 2);
  hmm.set_parameters(h.pi, h.a, h.mu, h.var);
  Eigen::MatrixXd x(3, 2);
  x << 0.3, -0.2, 3.1, 0.4, 0.5, 3.3;
  // Sum over all 27 state paths of p(path) p(x | path).
  double total = 0.0;
  Eigen::MatrixXd marginal = Eigen::MatrixXd::Zero(3, 3);
  for (int s0 = 0; s0 < 3; ++s0)
    for (int s1 = 0; s1 < 3; ++s1)
      for (int s2 = 0; s2 < 3; ++s2) {
        const int s[3] = {s0, s1, s2};
        double lp = std::log(h.pi(s0)) + std::log(h.a(s0, s1)) + std::log(h.a(s1, s2));
        for (int t = 0; t < 3; ++t)
          for (int d = 0; d < 2; ++d) lp += log_normal(x(t, d), h.mu(s[t], d), h.var(s[t], d));
        total += std::exp(lp);
        for (int t = 0; t < 3; ++t) marginal(t, s[t]) += std::exp(lp);
      }
  EXPECT_NEAR(hmm.log_likelihood(x), std::log(total), 1e-10);
  const Eigen::MatrixXd post = hmm.posteriors(x);
  EXPECT_TRUE(post.isApprox(marginal / total, 1e-9));
  // At the last frame the smoothed posterior is the filtered one.
  EXPECT_TRUE(hmm.filtered_last(x).isApprox(post.row(2).transpose(), 1e-9));
}

TEST(GaussianHmm, RecoversASyntheticThreeStateHmmAndNeverLosesLikelihood) {
  TrueHmm h;
  // 200 sequences x 50 frames = 10 000 observations.
  const auto data = sample(h, 200, 50, 2024);
  GaussianHmm hmm(3, 2);
  GaussianHmmOptions o;
  o.states = 3;
  o.max_iterations = 200;
  o.tolerance = 1e-7;
  o.seed = 5;
  const auto fit = hmm.fit(data, o);
  EXPECT_TRUE(fit.converged);
  ASSERT_GE(fit.log_likelihood.size(), 3u);
  // EM: the log likelihood never decreases (up to rounding of a sum over 10^4 frames).
  for (std::size_t i = 1; i < fit.log_likelihood.size(); ++i)
    EXPECT_GE(fit.log_likelihood[i], fit.log_likelihood[i - 1] - 1e-6) << "iteration " << i;
  // Match fitted states to true ones by the nearest mean.
  std::vector<int> perm(3);
  for (int s = 0; s < 3; ++s) {
    Eigen::Index best;
    (hmm.means().rowwise() - h.mu.row(s)).rowwise().squaredNorm().minCoeff(&best);
    perm[s] = static_cast<int>(best);
  }
  std::vector<int> sorted = perm;
  std::sort(sorted.begin(), sorted.end());
  ASSERT_EQ(sorted, (std::vector<int>{0, 1, 2})) << "two true states map to one fitted state";
  // Tolerances (about 3-4 standard errors at this sample size): means 0.1, variances 15 %
  // relative, transitions 0.04, initial distribution 0.12 (only 200 initial draws).
  for (int s = 0; s < 3; ++s) {
    for (int d = 0; d < 2; ++d) {
      EXPECT_NEAR(hmm.means()(perm[s], d), h.mu(s, d), 0.1) << "state " << s << " dim " << d;
      EXPECT_NEAR(hmm.variances()(perm[s], d), h.var(s, d), 0.15 * h.var(s, d))
          << "state " << s << " dim " << d;
    }
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(hmm.transition()(perm[s], perm[j]), h.a(s, j), 0.04) << s << " -> " << j;
    EXPECT_NEAR(hmm.initial()(perm[s]), h.pi(s), 0.12) << "state " << s;
  }
  // The fit explains the data at least as well as the true parameters do (it is the MLE).
  GaussianHmm truth(3, 2);
  truth.set_parameters(h.pi, h.a, h.mu, h.var);
  double true_ll = 0.0;
  for (const auto& x : data) true_ll += truth.log_likelihood(x);
  EXPECT_GE(fit.log_likelihood.back(), true_ll - 1e-6);
}

TEST(GaussianHmm, LongSequencesStayFiniteInLogSpace) {
  TrueHmm h;
  GaussianHmm hmm(3, 2);
  hmm.set_parameters(h.pi, h.a, h.mu, h.var);
  const auto data = sample(h, 1, 20000, 9);
  const double ll = hmm.log_likelihood(data[0]);
  EXPECT_TRUE(std::isfinite(ll));
  EXPECT_LT(ll, -1000.0);  // a probability space product would have underflowed to 0
  const Eigen::MatrixXd post = hmm.posteriors(data[0]);
  EXPECT_TRUE(post.allFinite());
  // log alpha + log beta - log p are sums of ~2e4 terms of size ~10: rounding ~1e-8 relative.
  EXPECT_NEAR(post.row(12345).sum(), 1.0, 1e-6);
}

TEST(GaussianHmm, TextRoundTripAndBadParameters) {
  TrueHmm h;
  GaussianHmm hmm(3, 2);
  hmm.set_parameters(h.pi, h.a, h.mu, h.var);
  const GaussianHmm back = GaussianHmm::from_text(hmm.to_text(), "<test>");
  EXPECT_TRUE(back.transition().isApprox(h.a, 1e-15));
  EXPECT_TRUE(back.variances().isApprox(h.var, 1e-15));
  EXPECT_THROW(GaussianHmm::from_text("gaussian_hmm 3 2\n0.5 0.5", "<test>"), gin::DataError);
  Eigen::MatrixXd bad = h.a;
  bad(0, 0) = 0.5;  // row no longer sums to 1
  EXPECT_THROW(hmm.set_parameters(h.pi, bad, h.mu, h.var), gin::Error);
}

TEST(GaussianHmm, ContextHasOnePosteriorPerFilledNodeAndZeroRowsForEmptySlots) {
  gin::features::SocialGraphBatch g;
  const int64_t c = gin::features::kNodeChannels, hist = 4, n = 3;
  g.nodes = torch::zeros({2, c, hist, n});
  g.mask = torch::zeros({2, hist, n});
  // sample 0: node 0 present in every frame, node 1 only in the last two, node 2 empty.
  g.mask[0].select(1, 0).fill_(1.0);
  g.mask[0][2][1] = 1.0;
  g.mask[0][3][1] = 1.0;
  g.nodes[0][gin::features::kChannelX].select(1, 1).fill_(4.0);
  // sample 1: node 2 missing at the reference (absent now): no context.
  g.mask[1][0][2] = 1.0;
  TrueHmm h;
  Eigen::MatrixXd mu4 = Eigen::MatrixXd::Zero(3, 4), var4 = Eigen::MatrixXd::Ones(3, 4);
  mu4.leftCols(2) = h.mu;
  GaussianHmm hmm(3, gin::algos::kHmmObservationDim);
  hmm.set_parameters(h.pi, h.a, mu4, var4);
  const auto ctx = gin::algos::hmm_context(hmm, g);
  ASSERT_EQ(ctx.sizes(), (std::vector<int64_t>{2, n, 3}));
  EXPECT_NEAR(ctx[0][0].sum().item<float>(), 1.0f, 1e-5);
  EXPECT_NEAR(ctx[0][1].sum().item<float>(), 1.0f, 1e-5);
  EXPECT_EQ(ctx[0][2].sum().item<float>(), 0.0f);
  EXPECT_EQ(ctx[1].sum().item<float>(), 0.0f);
  // node 1 sits at x = 4: state 1 (mean (4, 0)) is the most likely.
  EXPECT_EQ(ctx[0][1].argmax().item<int64_t>(), 1);
  const auto one_hot = gin::algos::hmm_context(hmm, g, true);
  EXPECT_EQ(one_hot[0][1][1].item<float>(), 1.0f);
  EXPECT_EQ(one_hot[0][1].sum().item<float>(), 1.0f);
  const auto seqs = gin::algos::hmm_sequences(g);
  ASSERT_EQ(seqs.size(), 2u);
  EXPECT_EQ(seqs[0].rows(), 4);
  EXPECT_EQ(seqs[1].rows(), 2);
}

TEST(GaussianHmm, AgentActsOnTheHmmContextOfAFittedFile) {
  TrueHmm h;
  Eigen::MatrixXd mu4 = Eigen::MatrixXd::Zero(3, 4), var4 = Eigen::MatrixXd::Ones(3, 4);
  mu4.leftCols(2) = h.mu;
  GaussianHmm hmm(3, gin::algos::kHmmObservationDim);
  hmm.set_parameters(h.pi, h.a, mu4, var4);
  const std::string file = ::testing::TempDir() + "agent_hmm.txt";
  gin::io::write_file_atomic(file, hmm.to_text());
  gin::Config c = gin::algos::testing::small_config("gin");
  c.model.encoder = gin::EncoderKind::hmm;
  c.features.history = 3;
  EXPECT_THROW(gin::algos::make_agent(c), gin::ConfigError);  // no HMM file named
  c.model.pretrained_encoder = file;
  auto agent = gin::algos::make_agent(c);
  EXPECT_EQ(agent->name(), "gin-hmm");
  gin::Frame f;
  f.ego.id = 0;
  gin::AgentState other;
  other.id = 3;
  other.x = 4.0;
  f.agents.push_back(other);
  gin::algos::ActingState acting;
  const auto r = agent->act(acting, f, {}, gin::algos::ActMode::kDeterministic);
  EXPECT_TRUE(std::isfinite(r.action[0]) && std::isfinite(r.action[1]));
  EXPECT_LE(std::abs(r.action[0]), 1.0);
  c.model.hmm_states = 2;
  EXPECT_THROW(gin::algos::make_agent(c), gin::ConfigError);  // file has 3 states
}

}  // namespace
