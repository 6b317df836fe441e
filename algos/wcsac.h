#pragma once
/// The one algorithm behind algos/agent.h (read that file for the API): WCSAC composed of
///  * a state encoder (algos/state_encoders.h): single frame, a learned context encoder
///    (social, vgru, random_noise) or the HMM posterior;
///  * the pooling head (max pool or fusion + DAP), the actor, twin Q with polyak targets and the
///    entropy weight beta;
///  * optionally the Gaussian cost critic with CVaR, kappa and damp (algos/cost_critic.h); absent,
///    the objective is SAC's;
///  * optionally the online predictor (algos/online_predictor.h): the encoder and decoder
///    trained by the prediction loss, the hazard cost from the decoder's trajectories.
/// SAC, WCSAC and GIN are compositions the configuration chooses (make_agent; the rules between
/// algo.name and model.encoder are checked when the configuration is read, gin/config.cpp):
///   algo.name  model.encoder           state encoder  cost critic           predictor
///   sac        none                    single frame   no                    no
///   wcsac      none                    single frame   algo.cost_constraint  no
///   gin        social | vgru           context (H)    algo.cost_constraint  algo.prediction
///   gin        random_noise            context (H)    algo.cost_constraint  no
///   gin        hmm                     HMM (H)        algo.cost_constraint  no  ("gin-hmm")
/// The maths lives in algos/wcsac_math.h.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <ATen/core/Generator.h>
#include <torch/nn/pimpl.h>
#include <torch/optim/adam.h>
#include <torch/types.h>

#include "algos/agent.h"
#include "algos/agent_networks.h"
#include "gin/features/social_graph.h"
#include "gin/options/algo.h"
#include "gin/options/features.h"
#include "gin/options/model.h"

namespace gin::algos {

class CostCritic;
class OnlinePredictor;
class StateEncoder;
struct NodeContext;

/// Everything the algorithm is built from (make_agent fills it from gin::Config).
struct AgentOptions {
  AlgoOptions algo;
  FeatureOptions features;
  ModelOptions model;
  long replay_size = 50000;
  double episode_steps = 1000;  ///< T of an episode, for algo.episode_cost_limit
  std::uint64_t seed = 1;       ///< root seed
  /// train.demo_share: share of each update batch from the demonstration store (0: no store),
  /// which holds up to demo_capacity steps (the warm-up's).
  double demo_share = 0.0;
  long demo_capacity = 0;
  /// train.demo_bc_weight: weight w of the actor's cloning term on the batch's demonstrations,
  /// w max(1, mean|Q|) mean((mu(s) - a_demo)^2) (0: none).
  double demo_bc_weight = 0.0;
  /// train.critic_warmup: updates (counted from the first) that leave the actor, the pooling
  /// head, the entropy weight and the multiplier as they are.
  long critic_warmup = 0;
};

/// The bootstrap targets the critics regress on for a batch (no gradient).
struct CriticTargets {
  torch::Tensor q;          ///< [B] soft_q_target (wcsac_math.h)
  torch::Tensor cost_mean;  ///< [B] cost_mean_target (undefined without a cost critic)
  /// [B] the cost critic's second head's target: cost_variance_target (algo.cost_variance w2)
  /// or cost_second_moment_target (second_moment); undefined without a cost critic
  torch::Tensor cost_variance;
};

/// The agent. Not thread-safe.
class Wcsac {
 public:
  /// Composes what `options` names (the table above). Throws ConfigError for a combination the
  /// table does not have, CheckpointError / DataError for an unreadable pretrained file.
  explicit Wcsac(const AgentOptions& options);
  ~Wcsac();

  /// "sac", "wcsac", "gin" or "gin-hmm" (checkpoints record it).
  std::string name() const { return name_; }
  /// Picks the action of each environment for its current observation; appends each frame to
  /// its ActingState. One batched forward pass over the environments; in kSample / kUniform mode
  /// the draws from the exploration generator happen in input order, so a fixed input sequence
  /// gives fixed results. A batch of one gives the numbers of acting on that environment alone.
  std::vector<ActResult> act(const std::vector<ActInput>& inputs, ActMode mode);
  /// A batch of one.
  ActResult act(ActingState& state, const Frame& frame, const replay::PathFeatures& path,
                ActMode mode);
  /// Records a step in the agent's replay with cost + aux_cost.
  /// Counts one environment step (learning-rate schedule and aux-cost start read it).
  void observe(const Transition& transition);
  /// One gradient step on a batch sampled from the agent's replay (sample_batch()).
  UpdateStats update();
  /// One gradient step on the given batch (sampled from a store with this agent's windows).
  UpdateStats update(const replay::SampledBatch& batch);
  /// One behaviour-cloning step on a batch from the replay: the pooling head and the actor
  /// (on the state the RL losses read) move the deterministic action tanh(mean) towards the
  /// recorded action (mean squared error), and the actor's log std towards the spread of the
  /// recorded actions around that mean (their likelihood with the mean held), Adam at algo.lr,
  /// gradient clip algo.grad_clip. Returns the squared error.
  double clone_update();
  /// Writes the full training state into `dir` (agent.pt; replay.bin when with_replay).
  void save(const std::string& dir, bool with_replay) const;
  /// Restores what save() wrote; replay.bin is read when present. Throws CheckpointError.
  void load(const std::string& dir);
  /// Environment steps observed and updates done.
  long env_steps() const { return env_steps_; }
  long updates() const { return updates_; }
  /// The agent's replay.
  replay::FrameStore& replay() { return *replay_; }
  /// The demonstration store (train.demo_share > 0), else nullptr.
  const replay::FrameStore* demonstrations() const { return demo_replay_.get(); }
  /// The batch update() trains on: algo.batch_size samples, the demonstration share of them
  /// from the demonstration store once it holds a transition (first), the rest from the replay.
  replay::SampledBatch sample_batch();

  /// The targets update() would regress on for `batch` (the same code), without a gradient
  /// step; draws a' ~ pi(s') from the exploration generator.
  CriticTargets critic_targets(const replay::SampledBatch& batch);
  /// Prediction loss and ADE of a batch of prediction windows, without a gradient step; throws
  /// gin::Error without a predictor.
  std::pair<double, double> evaluate_prediction(const replay::SampledBatch& batch);
  /// Per-step cost limit d in use.
  double cost_limit() const { return cost_limit_; }
  const AgentOptions& options() const { return options_; }
  bool has_cost_critic() const { return cost_critic_ != nullptr; }
  bool has_predictor() const { return predictor_ != nullptr; }
  /// Frames of a state window.
  int history() const;
  /// The deterministic action act() takes, as a function of the five inputs of an exported
  /// policy (modules/export.h: nodes [B, C, H, N], adjacency [B, L+1, N, N], positions [B, N, 2],
  /// mask [B, H, N], path_features [B, F_k]; H = history()) -> [B, A]. Torch operators only, so
  /// the tracer can record it; throws gin::Error for the HMM state (its filter runs in Eigen).
  torch::Tensor policy_action(const std::vector<torch::Tensor>& inputs);
  /// What turns the window into the head's context: "single_frame", "hmm", or the context
  /// encoder's kind (social, vgru, random_noise).
  std::string state_kind() const;

  /// Every network (algos/agent_networks.h); public for tests and export.
  AgentNetworks networks{nullptr};

 private:
  struct Bootstrap {
    torch::Tensor next_state, next_action, q_target;
  };
  /// The state [B, S] = [head(context), F_k scaled] (S = fusion_dim + F, F = 10 with
  /// features.leader, else 5). `path` [B, >= F]: its first F values are read.
  torch::Tensor state(const NodeContext& context, const torch::Tensor& path);
  /// Contexts of s and s' of a batch (one graph build and one encoder pass over 2B windows).
  std::pair<NodeContext, NodeContext> batch_contexts(const replay::SampledBatch& batch,
                                                     UpdateStats& stats);
  /// s' of a batch, a' ~ pi(s') and the soft Q target (no gradient).
  Bootstrap bootstrap(const NodeContext& next_context, const replay::SampledBatch& batch,
                      const torch::Tensor& beta);
  /// The critic step (Q, the head, the cost critic) on the batch; fills the critic fields of
  /// `stats`; returns the state s it trained on (detached in the critic warm-up).
  torch::Tensor critic_step(const NodeContext& context, const NodeContext& next_context,
                            const replay::SampledBatch& batch, const torch::Tensor& beta,
                            bool warmup, UpdateStats& stats);
  /// The actor step on the detached state, the multiplier's step before it and the entropy
  /// weight's after it.
  void actor_step(const torch::Tensor& s, const torch::Tensor& beta,
                  const replay::SampledBatch& batch, UpdateStats& stats);
  /// train.demo_bc_weight: the behaviour-cloning term of the actor loss on the batch's
  /// demonstration rows; q_pi is min(Q1, Q2) of the policy's actions [B].
  torch::Tensor demo_bc_term(const torch::Tensor& s, const torch::Tensor& q_pi,
                             const replay::SampledBatch& batch, UpdateStats& stats);
  /// Parameters trained by the critic loss besides the cost critic's: Q, the head, and the
  /// encoder with algo.rl_grad_to_encoder.
  std::vector<torch::Tensor> critic_parameters() const;
  std::vector<torch::Tensor> cost_parameters() const;
  void set_learning_rates(double lr);

  AgentOptions options_;
  std::string name_;
  double cost_limit_ = 0.0;
  long env_steps_ = 0;
  long updates_ = 0;
  long clone_updates_ = 0;  ///< clone_update() calls (the predictor's cadence in the clone)
  std::unique_ptr<StateEncoder> state_encoder_;
  std::unique_ptr<CostCritic> cost_critic_;
  std::unique_ptr<OnlinePredictor> predictor_;
  std::unique_ptr<features::SocialGraphBuilder> state_graph_;  ///< H = state_encoder_->history()
  std::unique_ptr<replay::FrameStore> replay_;
  std::unique_ptr<replay::FrameStore> demo_replay_;  ///< train.demo_share > 0
  torch::Tensor path_scales_;  ///< [F]: what state() multiplies the path features by
  at::Generator explore_generator_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_, beta_optimizer_;
  std::unique_ptr<torch::optim::Adam> clone_optimizer_;  ///< made by the first clone_update()
};

}  // namespace gin::algos
