#pragma once
/// The algorithm API the runner drives: one `Agent` interface for SAC, WCSAC and GIN.
///
/// A training loop, written against this interface only:
///
///   auto agent = gin::algos::make_agent(config);          // sac | wcsac | gin, ablations
///   obs = env.reset(seed);  agent->begin_episode();
///   for (long step = 0; step < total; ++step) {
///     const auto mode = step < config.train.random_steps ? ActMode::kUniform : ActMode::kSample;
///     const ActResult act = agent->act(obs.frame, obs.path_features, mode);
///     const StepResult r = env.step(act.action);
///     agent->observe({obs.frame, obs.path_features, act.action, r.reward, r.cost,
///                     r.terminated, r.truncated, r.observation.frame,
///                     r.observation.path_features});
///     if (step >= config.train.update_after) stats = agent->update();
///     if (r.terminated || r.truncated) { obs = env.reset(next_seed); agent->begin_episode(); }
///     else obs = r.observation;
///   }
///   agent->save(dir); ... agent->load(dir);   // exact: continuing gives the same numbers
///
/// Evaluation: ActMode::kDeterministic (tanh of the mean; no generator is consumed, so
/// evaluation does not perturb training's random streams).
///
/// What each algorithm is:
///  * Sac    single-frame state [MaxPool(9 features per vehicle), F_k] (261 at paper sizes);
///           twin Q with the min in the target and the actor loss; automatic entropy tuning
///           (beta = softplus(raw), target entropy -|A|); polyak targets (clone()).
///  * Wcsac  Sac + Gaussian cost critic (Qc, Vc), CVaR at risk level alpha, safety weight
///           kappa = softplus(raw) learned against the per-step limit d, the damp term.
///           algo.cost_constraint false turns the cost terms off (the SAC objective).
///  * Gin    Wcsac on [DAP(Z), F_k] (or MaxPool(Z) with model.head maxpool), Z from the context
///           encoder (social | vgru | random_noise) over H frames; encoder + decoder trained by
///           the masked L1 prediction loss (Eq. 7) on the 2H windows of the replay; Z detached
///           for the RL losses unless algo.rl_grad_to_encoder; the Eq. 9 hazard of the predicted
///           trajectories adds algo.aux_cost_value to the cost from algo.aux_cost_start.
/// The pooling head (max pool or fusion + DAP) is trained by the critic losses; the actor reads
/// the state detached from it (the usual shared-encoder SAC convention); the bootstrap targets
/// use the online head without gradient and the polyak target critics.
#include <array>
#include <memory>
#include <string>

#include "gin/replay/frame_store.h"
#include "gin/scene.h"

namespace gin {
struct Config;
}

namespace gin::algos {

/// How act() picks the action.
enum class ActMode {
  kSample,         ///< a ~ pi(.|s), drawn from the agent's exploration generator
  kDeterministic,  ///< tanh(mean): evaluation
  kUniform,        ///< uniform in [-1, 1]^2 from the exploration generator (warm-up steps)
};

/// What act() returns.
struct ActResult {
  replay::Action action{};   ///< [acc, steer] in [-1, 1]
  bool hazard = false;       ///< Eq. 9 fired for the predicted trajectories (GIN with aux cost)
  double aux_cost = 0.0;     ///< what observe() will add to this step's cost (0 before the start)
};

/// One environment step, as observe() records it.
struct Transition {
  Frame frame;
  replay::PathFeatures path{};
  replay::Action action{};
  double reward = 0.0;
  double cost = 0.0;          ///< environment cost (the agent adds its own auxiliary cost)
  bool terminated = false;    ///< true end: no bootstrap
  bool truncated = false;     ///< time limit: bootstrap through it
  Frame next_frame;
  replay::PathFeatures next_path{};
};

/// Everything one update measured. Fields that do not apply to an algorithm stay 0 and the
/// matching has_* flag is false.
struct UpdateStats {
  bool has_cost = false;        ///< the cost critic and kappa were updated
  bool has_prediction = false;  ///< the encoder and decoder were updated
  double q_loss = 0, actor_loss = 0, entropy_loss = 0;
  double cost_mean_loss = 0, cost_variance_loss = 0, kappa_loss = 0;
  double prediction_loss = 0;   ///< masked L1 on displacements (Eq. 7), m per frame
  double prediction_ade = 0;    ///< masked ADE of the predicted positions on the batch, m
  double q_mean = 0, qc_mean = 0, vc_mean = 0, cvar_mean = 0;
  double kappa = 0, beta = 0, damp = 0;
  double entropy = 0;           ///< -mean log pi of the actor's samples
  double actor_grad_norm = 0, critic_grad_norm = 0, cost_grad_norm = 0, prediction_grad_norm = 0;
  double lr = 0;                ///< learning rate of this update (linear decay)
  /// Where the time went (ms): sampling and unpacking frames, building the s / s' graphs, the
  /// encoder forward for s and s', the prediction step (graph, forward, backward, step), the
  /// RL losses and steps.
  double sample_ms = 0, graph_ms = 0, encode_ms = 0, prediction_ms = 0, rl_ms = 0;
};

/// The interface every algorithm implements. Not thread-safe.
class Agent {
 public:
  virtual ~Agent() = default;
  /// "sac", "wcsac" or "gin".
  virtual std::string name() const = 0;
  /// Clears the acting history (call after every env reset).
  virtual void begin_episode() = 0;
  /// Picks the action for the current observation; appends the frame to the acting history.
  virtual ActResult act(const Frame& frame, const replay::PathFeatures& path, ActMode mode) = 0;
  /// Records a step in the agent's replay (cost + the auxiliary cost of the last act()).
  /// Counts one environment step (learning-rate schedule and aux-cost start read it).
  virtual void observe(const Transition& transition) = 0;
  /// One gradient step on a batch sampled from the agent's replay.
  virtual UpdateStats update() = 0;
  /// One gradient step on the given batch (sampled from a store with this agent's windows).
  virtual UpdateStats update(const replay::SampledBatch& batch) = 0;
  /// Writes the full training state into `dir` (agent.pt; replay.bin when with_replay).
  virtual void save(const std::string& dir, bool with_replay) const = 0;
  /// Restores what save() wrote; replay.bin is read when present. Throws CheckpointError.
  virtual void load(const std::string& dir) = 0;
  /// Environment steps observed and updates done.
  virtual long env_steps() const = 0;
  virtual long updates() const = 0;
  /// The agent's replay.
  virtual replay::FrameStore& replay() = 0;
};

/// Builds the agent the configuration asks for: algo.name (sac | wcsac | gin), model.encoder,
/// model.head and the ablation switches (algo.cost_constraint, features.wedge, algo.aux_cost,
/// algo.prediction). Seeds derive from config.seed ("torch", "explore", "replay").
/// Throws ConfigError for combinations that cannot work (e.g. gin with encoder none).
std::unique_ptr<Agent> make_agent(const Config& config);

}  // namespace gin::algos
