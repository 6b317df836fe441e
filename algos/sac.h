#pragma once
/// Sac, Wcsac and Gin: the three agents behind algos/agent.h (read that file for the API and
/// what each one is). The maths helpers live in algos/wcsac_math.h.
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <ATen/core/Generator.h>
#include <torch/nn/pimpl.h>
#include <torch/optim/adam.h>
#include <torch/serialize/archive.h>
#include <torch/types.h>

#include "algos/agent.h"
#include "gin/features/social_graph.h"
#include "gin/options/algo.h"
#include "gin/options/features.h"
#include "gin/options/model.h"
#include "modules/actor_critic.h"
#include "modules/decoder.h"
#include "modules/encoders.h"
#include "modules/heads.h"

namespace gin::algos {

/// Reads the sub-archive `key` into `module`; throws CheckpointError naming every tensor whose
/// shape in the checkpoint differs from the module's (Module::load alone would silently resize).
void load_module_checked(torch::serialize::InputArchive& archive, const std::string& key,
                         torch::nn::Module& module);

/// Everything an agent is built from (make_agent fills it from gin::Config).
struct AgentOptions {
  AlgoOptions algo;
  FeatureOptions features;
  ModelOptions model;
  long replay_size = 50000;
  double episode_steps = 1000;   ///< T of an episode, for algo.episode_cost_limit
  std::uint64_t seed = 1;        ///< root seed
};

/// The per-node input of a pooling head, for a batch of states.
struct NodeContext {
  torch::Tensor features;   ///< [B, N, F]: 9 single-frame features (baselines) or Z (GIN)
  torch::Tensor positions;  ///< [B, N, 2] ego frame at the reference, m
  torch::Tensor mask;       ///< [B, N] 1 = slot filled
};

/// The bootstrap targets the critics regress on for a batch (no gradient).
struct CriticTargets {
  torch::Tensor q;              ///< [B] soft_q_target (wcsac_math.h)
  torch::Tensor cost_mean;      ///< [B] cost_mean_target (undefined without a cost critic)
  torch::Tensor cost_variance;  ///< [B] cost_variance_target (undefined without a cost critic)
};

/// SAC with the single-frame max-pool state. The base of Wcsac and Gin.
class Sac : public Agent {
 public:
  explicit Sac(const AgentOptions& options);
  std::string name() const override { return "sac"; }
  using Agent::act;
  std::vector<ActResult> act(const std::vector<ActInput>& inputs, ActMode mode) override;
  void observe(const Transition& transition) override;
  UpdateStats update() override;
  UpdateStats update(const replay::SampledBatch& batch) override;
  void save(const std::string& dir, bool with_replay) const override;
  void load(const std::string& dir) override;
  long env_steps() const override { return env_steps_; }
  long updates() const override { return updates_; }
  replay::FrameStore& replay() override { return *replay_; }

  /// The state [B, S] = [head(context), F_k] (S = fusion_dim + 5).
  torch::Tensor state(const NodeContext& context, const torch::Tensor& path);
  /// The targets update() would regress on for `batch` (the same code), without a gradient
  /// step; draws a' ~ pi(s') from the exploration generator.
  CriticTargets critic_targets(const replay::SampledBatch& batch);
  /// Per-step cost limit d in use.
  double cost_limit() const { return cost_limit_; }
  const AgentOptions& options() const { return options_; }

  // Public for tests and export: the networks.
  // (Sac(options) builds the single-frame agent; derived classes use the protected form.)
  modules::SquashedGaussianActor actor{nullptr};
  modules::TwinQ q{nullptr};
  modules::TwinQ q_target{nullptr};
  modules::MaxPoolHead maxpool_head{nullptr};       ///< used when model.head is maxpool
  modules::FusionDapHead dap_head{nullptr};         ///< used when model.head is dap
  torch::Tensor beta_raw;                           ///< beta = softplus(beta_raw)

 protected:
  /// Sets up windows, graph builder, replay and generators; builds no network.
  Sac(const AgentOptions& options, int history, int prediction_window);
  /// Builds head, actor, twin Q, beta and their optimisers for contexts of `context_features`.
  void build(int64_t context_features);
  /// Creates the critic optimiser over critic_parameters() + cost_parameters() (call last).
  void finish_build();
  /// Contexts of a batch of windows; `grad` lets gradients reach whatever made them.
  virtual NodeContext contexts(const std::vector<features::FrameWindow>& windows, bool grad);
  /// Contexts of s and s' (derived classes may compute both in one pass).
  virtual std::pair<NodeContext, NodeContext> batch_contexts(const replay::SampledBatch& batch,
                                                             UpdateStats& stats);
  /// Runs before the RL losses (GIN: the prediction step).
  virtual void pre_rl_update(const replay::SampledBatch& batch, UpdateStats& stats) {}
  /// s' of a batch, a' ~ pi(s') and the soft Q target (no gradient).
  struct Bootstrap {
    torch::Tensor next_state, next_action, q_target;
  };
  Bootstrap bootstrap(const NodeContext& next_context, const replay::SampledBatch& batch,
                      const torch::Tensor& beta);
  /// Cost-critic hooks (Wcsac): targets, extra critic loss, extra actor term, post-critic steps.
  virtual std::pair<torch::Tensor, torch::Tensor> cost_targets(const torch::Tensor& s,
                                                               const Bootstrap& next,
                                                               const replay::SampledBatch& batch);
  virtual torch::Tensor cost_critic_loss(const torch::Tensor& s, const Bootstrap& next,
                                         const replay::SampledBatch& batch, UpdateStats& stats);
  virtual torch::Tensor actor_cost_term(const torch::Tensor& s, const torch::Tensor& action,
                                        UpdateStats& stats);
  virtual void after_critic_step(UpdateStats& stats) {}
  virtual void after_update() {}
  /// After contexts() of an acting batch (Gin): the Eq. 8 hazard of each row when `hazard`,
  /// and the prediction of the rows whose ActingState records one. Default: nothing.
  virtual void acting_outputs(const std::vector<ActInput>& inputs, bool hazard,
                              std::vector<ActResult>& results) {}
  virtual void save_extra(torch::serialize::OutputArchive& archive) const {}
  virtual void load_extra(torch::serialize::InputArchive& archive) {}
  /// Parameters trained by the critic loss (Q, head; derived classes add theirs).
  virtual std::vector<torch::Tensor> critic_parameters() const;
  /// Extra critic-loss parameter groups clipped and reported separately (cost critic).
  virtual std::vector<torch::Tensor> cost_parameters() const { return {}; }
  /// Sets the learning rate of every RL optimiser (called at the start of each update).
  virtual void set_learning_rates(double lr);

  AgentOptions options_;
  int history_ = 1;             ///< frames of a state window
  int prediction_window_ = 0;   ///< frames of a prediction window (GIN)
  double cost_limit_ = 0.0;
  long env_steps_ = 0;
  long updates_ = 0;
  std::unique_ptr<features::SocialGraphBuilder> state_graph_;  ///< H = history_
  std::unique_ptr<replay::FrameStore> replay_;
  at::Generator explore_generator_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_, beta_optimizer_;
};

/// SAC + the Gaussian cost critic, CVaR, kappa and damp (REFERENCE.md, WCSAC).
class Wcsac : public Sac {
 public:
  explicit Wcsac(const AgentOptions& options);
  std::string name() const override { return "wcsac"; }

  modules::GaussianCostCritic cost{nullptr};
  modules::GaussianCostCritic cost_target{nullptr};
  torch::Tensor kappa_raw;  ///< kappa = softplus(kappa_raw)

 protected:
  Wcsac(const AgentOptions& options, int history, int prediction_window);
  /// Adds the cost critic and kappa after Sac::build (call from constructors).
  void build_cost();
  std::pair<torch::Tensor, torch::Tensor> cost_targets(const torch::Tensor& s, const Bootstrap& next,
                                                       const replay::SampledBatch& batch) override;
  torch::Tensor cost_critic_loss(const torch::Tensor& s, const Bootstrap& next,
                                 const replay::SampledBatch& batch, UpdateStats& stats) override;
  torch::Tensor actor_cost_term(const torch::Tensor& s, const torch::Tensor& action,
                                UpdateStats& stats) override;
  void after_critic_step(UpdateStats& stats) override;
  void after_update() override;
  void set_learning_rates(double lr) override;
  void save_extra(torch::serialize::OutputArchive& archive) const override;
  void load_extra(torch::serialize::InputArchive& archive) override;
  std::vector<torch::Tensor> cost_parameters() const override;

  /// Mean and variance targets given the current critic's Qc(s, a).
  std::pair<torch::Tensor, torch::Tensor> cost_targets_given(const torch::Tensor& current_mean,
                                                             const Bootstrap& next,
                                                             const replay::SampledBatch& batch);

  bool constrained_ = true;      ///< algo.cost_constraint
  torch::Tensor cvar_buffer_;    ///< CVaR(s, a_buffer) of the last critic step, detached [B]
  std::unique_ptr<torch::optim::Adam> kappa_optimizer_;
};

/// WCSAC on [DAP(Z), F_k] with the social encoder, the decoder and the auxiliary hazard cost.
class Gin : public Wcsac {
 public:
  explicit Gin(const AgentOptions& options);
  std::string name() const override { return "gin"; }

  modules::ContextEncoder encoder{nullptr};
  modules::TrajectoryDecoder decoder{nullptr};

  /// Prediction loss and ADE of a batch of prediction windows, without a gradient step.
  std::pair<double, double> evaluate_prediction(const replay::SampledBatch& batch);

 protected:
  NodeContext contexts(const std::vector<features::FrameWindow>& windows, bool grad) override;
  std::pair<NodeContext, NodeContext> batch_contexts(const replay::SampledBatch& batch,
                                                     UpdateStats& stats) override;
  void pre_rl_update(const replay::SampledBatch& batch, UpdateStats& stats) override;
  void acting_outputs(const std::vector<ActInput>& inputs, bool hazard,
                      std::vector<ActResult>& results) override;
  void save_extra(torch::serialize::OutputArchive& archive) const override;
  void load_extra(torch::serialize::InputArchive& archive) override;
  std::vector<torch::Tensor> critic_parameters() const override;

  struct PredictionResult {
    torch::Tensor loss;  ///< scalar
    double ade = 0.0;
  };
  PredictionResult prediction(const replay::SampledBatch& batch, bool training);
  NodeContext encode(const features::SocialGraphBatch& graph, bool grad);

  bool predicts_ = false;  ///< the encoder + decoder are trained (social / vgru, algo.prediction)
  std::unique_ptr<features::SocialGraphBuilder> prediction_graph_;
  std::unique_ptr<torch::optim::Adam> prediction_optimizer_;
  at::Generator prediction_generator_;
  features::SocialGraphBatch last_graph_;     ///< graph of the last contexts() call (scratch
  modules::EncoderOutput last_encoding_;      ///< of act(): its encoding, read by acting_outputs)
};

}  // namespace gin::algos
