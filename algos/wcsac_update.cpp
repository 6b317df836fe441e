// The learning half of the agent (algos/wcsac.h): batches, the behaviour-cloning step, the
// bootstrap targets and the SAC / WCSAC / GIN update.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <tuple>

#include <torch/torch.h>

#include "algos/cost_critic.h"
#include "algos/module_util.h"
#include "algos/online_predictor.h"
#include "algos/state_encoders.h"
#include "algos/wcsac.h"
#include "algos/wcsac_math.h"
#include "gin/error.h"

namespace gin::algos {
namespace {

using Clock = std::chrono::steady_clock;
namespace F = torch::nn::functional;

/// Target entropy per action dimension (SAC: -|A|).
constexpr double kTargetEntropyPerDimension = -1.0;
/// Recorded actions are clipped to this before atanh in the clone's likelihood term.
constexpr double kCloneActionBound = 0.995;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void check_finite(double value, const char* what) {
  if (!std::isfinite(value)) throw NumericalError(std::string("non-finite ") + what);
}

}  // namespace

replay::SampledBatch Wcsac::sample_batch() {
  const int size = options_.algo.batch_size;
  if (!demo_replay_ || demo_replay_->transitions() == 0) return replay_->sample(size);
  // At least one sample from each store; a batch of one comes from the demonstrations.
  const int demos = std::clamp(static_cast<int>(std::lround(options_.demo_share * size)), 1,
                               std::max(size - 1, 1));
  replay::SampledBatch batch =
      demos == size ? demo_replay_->sample(size)
                    : replay::concat_batches(demo_replay_->sample(demos), replay_->sample(size - demos));
  batch.demonstrations = demos;
  return batch;
}

UpdateStats Wcsac::update() {
  const auto t0 = Clock::now();
  const auto batch = sample_batch();
  const double sample_ms = ms_since(t0);
  UpdateStats stats = update(batch);
  stats.sample_ms = sample_ms;
  return stats;
}

double Wcsac::clone_update() {
  const auto& algo = options_.algo;
  const replay::SampledBatch batch = replay_->sample(algo.batch_size);
  // GIN's predictor learns on the same batches (every algo.prediction_every-th), so that the
  // actor is cloned on the context of a trained encoder, which then changes less under it.
  if (predictor_ && clone_updates_ % algo.prediction_every == 0) {
    UpdateStats unused;
    predictor_->update(batch, algo.lr, unused);
  }
  ++clone_updates_;
  std::vector<features::FrameWindow> windows;
  windows.reserve(batch.size());
  for (const auto& w : batch.state_windows) windows.push_back(features::FrameWindow::of(w));
  const NodeContext context = state_encoder_->encode(state_graph_->build_batch(windows), true);
  const torch::Tensor s = state(context, batch.path_features);
  // The mean by squared error on the actions; the spread (log std) by the likelihood of the
  // actions' pre-squash values around the detached mean, so that the stochastic policy that
  // acts after the clone has the expert's spread, not its initial std of 1.
  const auto out = networks->actor->forward(s, true);
  const torch::Tensor mse = F::mse_loss(out.action, batch.action);
  const torch::Tensor u = torch::atanh(batch.action.clamp(-kCloneActionBound, kCloneActionBound));
  const torch::Tensor spread = -modules::squashed_gaussian_log_prob(
                                    u, out.mean.detach(), networks->actor->log_std(networks->actor->trunk->forward(s)))
                                    .mean();
  const torch::Tensor loss = mse + spread;
  const std::vector<torch::Tensor> params =
      concat(networks->actor->parameters(), networks->head_parameters());
  if (!clone_optimizer_)
    clone_optimizer_ =
        std::make_unique<torch::optim::Adam>(params, torch::optim::AdamOptions(algo.lr));
  clone_optimizer_->zero_grad();
  loss.backward();
  clip_gradients(params, algo.grad_clip);
  clone_optimizer_->step();
  return mse.item<double>();
}

std::pair<NodeContext, NodeContext> Wcsac::batch_contexts(const replay::SampledBatch& batch,
                                                          UpdateStats& stats) {
  // s and s' of the whole batch in one graph build and one encoder pass (2B rows).
  const auto t0 = Clock::now();
  std::vector<features::FrameWindow> windows;
  windows.reserve(2 * batch.size());
  for (const auto& w : batch.state_windows) windows.push_back(features::FrameWindow::of(w));
  for (const auto& w : batch.next_state_windows) windows.push_back(features::FrameWindow::of(w));
  const auto graph = state_graph_->build_batch(windows);
  stats.graph_ms += ms_since(t0);
  const auto t1 = Clock::now();
  const NodeContext both = state_encoder_->encode(graph, true);
  stats.encode_ms += ms_since(t1);
  const int64_t b = static_cast<int64_t>(batch.size());
  return {both.rows(0, b), both.rows(b, b)};
}

Wcsac::Bootstrap Wcsac::bootstrap(const NodeContext& next_context,
                                  const replay::SampledBatch& batch, const torch::Tensor& beta) {
  torch::NoGradGuard no_grad;
  Bootstrap b;
  b.next_state = state(next_context, batch.next_path_features);
  const auto next = networks->actor->forward(b.next_state, false, explore_generator_);
  b.next_action = next.action;
  const auto target = networks->q_target->forward(b.next_state, b.next_action);
  // Only a true end stops the bootstrap: a time-limit truncation bootstraps through s'.
  b.q_target = soft_q_target(batch.reward, batch.terminated, options_.algo.gamma, target.q1,
                             target.q2, next.log_prob, beta);
  return b;
}

CriticTargets Wcsac::critic_targets(const replay::SampledBatch& batch) {
  torch::NoGradGuard no_grad;
  UpdateStats unused;
  const auto [context, next_context] = batch_contexts(batch, unused);
  const Bootstrap next = bootstrap(next_context, batch, F::softplus(networks->beta_raw).detach());
  CriticTargets t;
  t.q = next.q_target;
  if (cost_critic_) {
    const torch::Tensor s = state(context, batch.path_features);
    std::tie(t.cost_mean, t.cost_variance) = cost_critic_->targets(
        networks->cost->forward(s, batch.action).mean, next.next_state, next.next_action, batch);
  }
  return t;
}

std::pair<double, double> Wcsac::evaluate_prediction(const replay::SampledBatch& batch) {
  GIN_CHECK(predictor_, "evaluate_prediction: this agent has no trained predictor");
  return predictor_->evaluate(batch);
}

torch::Tensor Wcsac::critic_step(const NodeContext& context, const NodeContext& next_context,
                                 const replay::SampledBatch& batch, const torch::Tensor& beta,
                                 bool warmup, UpdateStats& stats) {
  // Q, the head (the encoder with rl_grad_to_encoder) and the cost critic. In the critic
  // warm-up (train.critic_warmup) the head stays as the clone left it: the actor reads its
  // output, and would otherwise see its input change while it may not follow.
  const auto& algo = options_.algo;
  const Bootstrap next = bootstrap(next_context, batch, beta);
  const torch::Tensor s =
      warmup ? state(context, batch.path_features).detach() : state(context, batch.path_features);
  const auto qs = networks->q->forward(s, batch.action);
  const torch::Tensor q_loss =
      F::mse_loss(qs.q1, next.q_target) + F::mse_loss(qs.q2, next.q_target);
  const torch::Tensor critic_loss =
      cost_critic_ ? q_loss + cost_critic_->loss(s, next.next_state, next.next_action, batch, stats)
                   : q_loss;
  critic_optimizer_->zero_grad();
  critic_loss.backward();
  stats.critic_grad_norm = clip_gradients(critic_parameters(), algo.grad_clip);
  stats.cost_grad_norm = clip_gradients(cost_parameters(), algo.grad_clip);
  critic_optimizer_->step();
  stats.q_loss = q_loss.item<double>();
  stats.q_mean = qs.q1.mean().item<double>();
  return s;
}

torch::Tensor Wcsac::demo_bc_term(const torch::Tensor& s, const torch::Tensor& q_pi,
                                  const replay::SampledBatch& batch, UpdateStats& stats) {
  // The deterministic action's squared error to the demonstrations' actions, scaled by the
  // batch's mean |Q| (at least 1) so that the weight does not depend on the reward's scale.
  const int64_t demos = batch.demonstrations;
  const torch::Tensor mean_action = networks->actor->forward(s.narrow(0, 0, demos), true).action;
  const torch::Tensor mse = F::mse_loss(mean_action, batch.action.narrow(0, 0, demos));
  stats.demo_bc_loss = mse.item<double>();
  const double q_scale = std::max(1.0, q_pi.abs().mean().item<double>());
  return options_.demo_bc_weight * q_scale * mse;
}

void Wcsac::actor_step(const torch::Tensor& s, const torch::Tensor& beta,
                       const replay::SampledBatch& batch, UpdateStats& stats) {
  const auto& algo = options_.algo;
  const auto pi = networks->actor->forward(s, false, explore_generator_);
  const auto q_pi = networks->q->forward(s, pi.action);
  const torch::Tensor q_min = torch::min(q_pi.q1, q_pi.q2);
  torch::Tensor actor_loss = (beta * pi.log_prob - q_min).mean();
  if (options_.demo_bc_weight > 0.0 && batch.demonstrations > 0)
    actor_loss = actor_loss + demo_bc_term(s, q_min, batch, stats);
  if (cost_critic_) {
    // The multiplier steps after the critic, before the actor reads it (the updated weight).
    const torch::Tensor cvar_policy = cost_critic_->cvar_of(s, pi.action);
    cost_critic_->step_multiplier(cvar_policy, stats);
    actor_loss = actor_loss + cost_critic_->actor_term(cvar_policy, stats);
  }
  actor_optimizer_->zero_grad();
  actor_loss.backward();
  stats.actor_grad_norm = clip_gradients(networks->actor->parameters(), algo.grad_clip);
  actor_optimizer_->step();

  // Entropy weight (target -|A|).
  const double target_entropy = kTargetEntropyPerDimension * replay::kActionCount;
  const torch::Tensor entropy_loss =
      -(F::softplus(networks->beta_raw) * (pi.log_prob.detach() + target_entropy)).mean();
  beta_optimizer_->zero_grad();
  entropy_loss.backward();
  beta_optimizer_->step();
  stats.actor_loss = actor_loss.item<double>();
  stats.entropy_loss = entropy_loss.item<double>();
  stats.entropy = -pi.log_prob.mean().item<double>();
  check_finite(stats.actor_loss, "actor loss");
}

UpdateStats Wcsac::update(const replay::SampledBatch& batch) {
  GIN_CHECK(batch.size() > 0, "update needs a non-empty batch");
  const auto& algo = options_.algo;
  UpdateStats stats;
  stats.lr = linear_lr(env_steps_, algo.lr, algo.lr_final, algo.lr_decay_steps);
  set_learning_rates(stats.lr);

  // updates_ counts the updates before this one, and is checkpointed: a resumed run keeps
  // the same cadence.
  if (predictor_ && updates_ % algo.prediction_every == 0)
    predictor_->update(batch, stats.lr, stats);

  auto [context, next_context] = batch_contexts(batch, stats);
  const auto t_rl = Clock::now();
  const torch::Tensor beta = F::softplus(networks->beta_raw).detach();
  const bool warmup = updates_ < options_.critic_warmup;
  const torch::Tensor s_detached =
      critic_step(context, next_context, batch, beta, warmup, stats).detach();
  // The actor reads the detached state; in the critic warm-up (train.critic_warmup) the actor,
  // the entropy weight and the multiplier wait.
  if (warmup) {
    torch::NoGradGuard no_grad;
    stats.entropy =
        -networks->actor->forward(s_detached, false, explore_generator_).log_prob.mean().item<double>();
  } else {
    actor_step(s_detached, beta, batch, stats);
  }

  polyak_update(*networks->q_target, *networks->q, algo.polyak_tau);
  if (cost_critic_) cost_critic_->update_target(algo.polyak_tau);
  ++updates_;

  stats.beta = F::softplus(networks->beta_raw).item<double>();
  stats.rl_ms = ms_since(t_rl);
  check_finite(stats.q_loss, "Q loss");
  return stats;
}

}  // namespace gin::algos
