#pragma once
/// The types of the agent's API (the agent itself: algos/wcsac.h, one class for SAC, WCSAC and
/// GIN, which make_agent composes from the configuration).
///
/// A training loop:
///
///   auto agent = gin::algos::make_agent(config);          // sac | wcsac | gin, ablations
///   ActingState acting;                                   // one per environment
///   obs = env.reset(seed);  acting.reset();
///   for (long step = 0; step < total; ++step) {
///     const auto mode = step < config.train.random_steps ? ActMode::kUniform : ActMode::kSample;
///     const ActResult act = agent->act(acting, obs.frame, obs.path_features, mode);
///     const StepResult r = env.step(act.action);
///     agent->observe({obs.frame, obs.path_features, act.action, r.reward, r.cost, act.aux_cost,
///                     r.terminated, r.truncated, r.observation.frame,
///                     r.observation.path_features});
///     if (step >= config.train.update_after) stats = agent->update();
///     if (r.terminated || r.truncated) { obs = env.reset(next_seed); acting.reset(); }
///     else obs = r.observation;
///   }
///
/// K environments: one ActingState each, and one batched act() over their observations
/// (`agent->act({{&f0, &p0, &acting0}, {&f1, &p1, &acting1}}, mode)`); the agent keeps no
/// per-environment state of its own.
///   agent->save(dir); ... agent->load(dir);   // exact: continuing gives the same numbers
///
/// Evaluation: ActMode::kDeterministic (tanh of the mean; no generator is consumed, so
/// evaluation does not perturb training's random streams).
///
/// What each composition (algo.name) is:
///  * sac    single-frame state [MaxPool(9 features per vehicle), F_k] (261 at paper sizes);
///           twin Q with the min in the target and the actor loss; automatic entropy tuning
///           (beta = softplus(raw), target entropy -|A|); polyak targets (clone()).
///  * wcsac  sac + Gaussian cost critic (Qc, Vc), CVaR at risk level alpha, safety weight
///           kappa = softplus(raw) learned against the per-step limit d, the damp term.
///           algo.cost_constraint false turns the cost terms off (the SAC objective).
///  * gin    wcsac on [DAP(Z), F_k] (or MaxPool(Z) with model.head maxpool), Z from the context
///           encoder (social | vgru | random_noise) over H frames; encoder + decoder trained by
///           the masked L1 prediction loss (Eq. 6) on the 2H windows of the replay; Z detached
///           for the RL losses unless algo.rl_grad_to_encoder; the Eq. 8 hazard of the predicted
///           trajectories adds algo.aux_cost_value to the cost from algo.aux_cost_start.
/// The pooling head (max pool or fusion + DAP) is trained by the critic losses; the actor reads
/// the state detached from it (the usual shared-encoder SAC convention); the bootstrap targets
/// use the online head without gradient and the polyak target critics.
#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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

/// What an agent remembers of one environment's current episode: the frames act() has seen
/// (the last H are the acting window). One per environment, owned by the caller; reset() after
/// every env reset. Any agent accepts any ActingState (each keeps the frames its window needs).
class ActingState {
 public:
  /// record_prediction: act() returns what GIN predicted for this environment (ActResult::
  /// prediction; for pictures: gin render, gin tsne). Off, acting runs no decoder it does not
  /// need for the hazard.
  explicit ActingState(bool record_prediction = false) : record_prediction_(record_prediction) {}
  /// Forgets the episode (call after every env reset).
  void reset() { frames_.clear(); }
  bool records_prediction() const { return record_prediction_; }
  /// Appends the current frame and keeps the last `keep`; the acting window, oldest first,
  /// nullptr where the episode is shorter than `keep` (as the replay pads).
  std::vector<const Frame*> push(const Frame& frame, int keep);

 private:
  std::deque<Frame> frames_;
  bool record_prediction_ = false;
};

/// What GIN saw and predicted while acting on one environment: one entry per filled node slot
/// of the acting window, slot order (the ego, id 0, first). Every polyline is in the ego frame of
/// the acting step (origin at the ego, +x along its heading), metres.
struct ActingPrediction {
  std::vector<std::int64_t> ids;  ///< AgentState::id per filled slot
  std::vector<Polyline> history;  ///< observed positions, oldest first, ending at the current one
  std::vector<Polyline> future;   ///< current position then T_f predicted ones (empty polylines
                                  ///< when the agent has no trained predictor)
  std::vector<float> z;           ///< [ids.size(), z_dim] social context of those slots, row-major
  int z_dim = 0;
};

/// What act() returns for one environment.
struct ActResult {
  replay::Action action{};  ///< [acc, steer] in [-1, 1]
  bool hazard = false;      ///< Eq. 8 fired for the predicted trajectories (GIN with aux cost)
  double aux_cost = 0.0;    ///< the auxiliary cost of this step: copy it into Transition::aux_cost
  /// What GIN predicted (set only for an ActingState that records predictions, for agents with a
  /// social context, on a policy action: not on uniform warm-up steps without the hazard).
  std::optional<ActingPrediction> prediction;
};

/// One environment's input to a batched act().
struct ActInput {
  const Frame* frame = nullptr;
  const replay::PathFeatures* path = nullptr;
  ActingState* state = nullptr;
};

/// One environment step, as observe() records it.
struct Transition {
  Frame frame;
  replay::PathFeatures path{};
  replay::Action action{};
  double reward = 0.0;
  double cost = 0.0;        ///< environment cost
  double aux_cost = 0.0;    ///< ActResult::aux_cost of the act() that chose `action`
  bool terminated = false;  ///< true end: no bootstrap
  bool truncated = false;   ///< time limit: bootstrap through it
  Frame next_frame;
  replay::PathFeatures next_path{};
  int env = 0;  ///< which of the caller's environments (episode costs are summed per environment)
  /// An expert's step (the rule driver's warm-up): also kept in the demonstration store where
  /// the agent has one (train.demo_share).
  bool demonstration = false;
};

/// Everything one update measured. Fields that do not apply to an algorithm stay 0 and the
/// matching has_* flag is false.
struct UpdateStats {
  bool has_cost = false;        ///< the cost critic and kappa were updated
  bool has_prediction = false;  ///< the encoder and decoder were updated
  double q_loss = 0, actor_loss = 0, entropy_loss = 0;
  double cost_mean_loss = 0, cost_variance_loss = 0, kappa_loss = 0;
  double prediction_loss = 0;  ///< masked L1 on displacements (Eq. 6), m per frame
  double prediction_ade = 0;   ///< masked ADE of the predicted positions on the batch, m
  double q_mean = 0, qc_mean = 0, vc_mean = 0, cvar_mean = 0;
  double kappa = 0, beta = 0, damp = 0;
  double cvar_weight = 0;  ///< the actor's weight on CVaR (max(0, kappa - damp), or PID lambda)
  double entropy = 0;      ///< -mean log pi of the actor's samples
  double actor_grad_norm = 0, critic_grad_norm = 0, cost_grad_norm = 0, prediction_grad_norm = 0;
  double lr = 0;  ///< learning rate of this update (linear decay)
  double demo_bc_loss = 0;  ///< the actor's squared error on the demonstrations (train.demo_bc_weight)
  /// Where the time went (ms): sampling and unpacking frames, building the s / s' graphs, the
  /// encoder forward for s and s', the prediction step (graph, forward, backward, step), the
  /// RL losses and steps.
  double sample_ms = 0, graph_ms = 0, encode_ms = 0, prediction_ms = 0, rl_ms = 0;
};

/// The agent: one algorithm, WCSAC, whose compositions are SAC, WCSAC and GIN (algos/wcsac.h).
class Wcsac;

/// Builds the agent the configuration asks for: algo.name (sac | wcsac | gin), model.encoder,
/// model.head and the ablation switches (algo.cost_constraint, features.wedge, algo.aux_cost,
/// algo.prediction). Seeds derive from config.seed ("torch", "explore", "replay").
/// Throws ConfigError for combinations that cannot work (e.g. gin with encoder none).
std::unique_ptr<Wcsac> make_agent(const Config& config);

}  // namespace gin::algos
