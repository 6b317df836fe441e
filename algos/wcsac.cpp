#include "algos/wcsac.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <tuple>

#include <torch/torch.h>

#include "algos/checkpoint_io.h"
#include "algos/cost_critic.h"
#include "algos/module_util.h"
#include "algos/online_predictor.h"
#include "algos/predicted_hazard.h"
#include "algos/predictor_training.h"
#include "algos/state_encoders.h"
#include "algos/wcsac_math.h"
#include "gin/error.h"
#include "gin/io/atomic_file.h"
#include "gin/seed.h"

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

torch::Tensor name_tensor(const std::string& name) {
  std::vector<int64_t> chars(name.begin(), name.end());
  return torch::tensor(chars);
}

bool single_frame(const AlgoOptions& algo) {
  return algo.name == AlgoKind::sac || algo.name == AlgoKind::wcsac;
}

/// The composition's name; throws ConfigError for what the table in wcsac.h does not have
/// (gin/config.cpp rejects these when a file is read; options built in code land here).
std::string composition_name(const AgentOptions& o) {
  const EncoderKind encoder = o.model.encoder;
  if (single_frame(o.algo)) {
    if (encoder != EncoderKind::none)
      throw ConfigError(std::string("algo.name ") + config::name_of(o.algo.name) +
                        " uses the single-frame state: model.encoder must be 'none' (got '" +
                        config::name_of(encoder) +
                        "'); for an encoder use algo.name gin with algo.cost_constraint " +
                        (o.algo.name == AlgoKind::sac ? "false" : "true"));
    return config::name_of(o.algo.name);
  }
  if (encoder == EncoderKind::hmm) return "gin-hmm";
  if (encoder == EncoderKind::none)
    throw ConfigError(
        "algo.name gin needs model.encoder social, vgru, random_noise or hmm (got 'none')");
  return "gin";
}

GaussianHmm read_hmm(const AgentOptions& o) {
  const std::string& path = o.model.pretrained_encoder;
  if (path.empty())
    throw ConfigError(
        "model.encoder hmm needs model.pretrained_encoder: the hmm.txt of a "
        "gin pretrain run with model.encoder hmm");
  std::string text;
  try {
    text = io::read_file(path);
  } catch (const Error& e) {
    throw DataError(path + ": cannot read the HMM (" + e.what() + ")");
  }
  GaussianHmm hmm = GaussianHmm::from_text(text, path);
  if (hmm.states() != o.model.hmm_states || hmm.dim() != kHmmObservationDim)
    throw ConfigError(path + ": an HMM of " + std::to_string(hmm.states()) + " states and " +
                      std::to_string(hmm.dim()) + " dimensions; model.hmm_states is " +
                      std::to_string(o.model.hmm_states));
  return hmm;
}

/// Row `row` of an acting batch as the pictures read it; `predicted` [B, N, T, 2] or undefined.
ActingPrediction acting_prediction(const features::SocialGraphBatch& graph, const torch::Tensor& z,
                                   const torch::Tensor& predicted, int64_t row, int horizon) {
  const auto nodes = graph.nodes[row].contiguous();  // [C, H, N]
  const auto n_acc = nodes.accessor<float, 3>();
  const auto mask_tensor = graph.mask[row].contiguous();  // [H, N]
  const auto mask = mask_tensor.accessor<float, 2>();
  const auto valid = graph.valid[row].contiguous();
  const auto v = valid.accessor<float, 1>();
  const auto ids = graph.ids[row].contiguous();
  const auto id = ids.accessor<int64_t, 1>();
  const auto pos = graph.positions[row].contiguous();
  const auto p = pos.accessor<float, 2>();
  torch::Tensor future_tensor;
  if (predicted.defined()) future_tensor = predicted[row].contiguous();  // [N, T, 2]
  const int64_t frames = nodes.size(1);
  ActingPrediction out;
  std::vector<int64_t> slots;
  for (int64_t n = 0; n < nodes.size(2); ++n) {
    if (v[n] <= 0.f) continue;
    slots.push_back(n);
    out.ids.push_back(id[n]);
    Polyline history;
    for (int64_t t = 0; t < frames; ++t)
      if (mask[t][n] > 0.f)
        history.push_back({n_acc[features::kChannelX][t][n], n_acc[features::kChannelY][t][n]});
    out.history.push_back(std::move(history));
    Polyline future;
    if (future_tensor.defined()) {
      const auto f = future_tensor.accessor<float, 3>();
      future.push_back({p[n][0], p[n][1]});
      for (int k = 0; k < horizon; ++k) future.push_back({f[n][k][0], f[n][k][1]});
    }
    out.future.push_back(std::move(future));
  }
  const torch::Tensor zs =
      z[row].index_select(0, torch::tensor(slots, torch::kLong)).to(torch::kFloat).contiguous();
  out.z_dim = static_cast<int>(zs.size(1));
  out.z.assign(zs.data_ptr<float>(), zs.data_ptr<float>() + zs.numel());
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Composition

Wcsac::Wcsac(const AgentOptions& options)
    : options_(options),
      name_(composition_name(options)),
      explore_generator_(
          at::make_generator<at::CPUGeneratorImpl>(derive_seed(options.seed, "explore"))) {
  const auto& algo = options_.algo;
  const auto& model = options_.model;
  const int history = single_frame(algo) ? 1 : options_.features.history;

  // The state encoder (and, for GIN, the predictor sharing its encoder).
  if (single_frame(algo)) {
    state_encoder_ = single_frame_encoder(model.scale_inputs);
  } else if (model.encoder == EncoderKind::hmm) {
    state_encoder_ = hmm_state_encoder(read_hmm(options_), history);
  } else {
    // Built as offline pretraining builds them (seeds "torch-encoder", "noise").
    Predictor built(model, options_.features, options_.seed);
    if (!model.pretrained_encoder.empty()) built.load(model.pretrained_encoder);
    encoder = built.encoder;
    decoder = built.decoder;
    state_encoder_ = context_state_encoder(encoder, history, algo.rl_grad_to_encoder);
    if (algo.prediction &&
        (model.encoder == EncoderKind::social || model.encoder == EncoderKind::vgru))
      predictor_ = std::make_unique<OnlinePredictor>(encoder, decoder, options_.features, algo,
                                                     options_.seed);
  }

  FeatureOptions state_features = options_.features;
  state_features.history = history;
  state_graph_ = std::make_unique<features::SocialGraphBuilder>(state_features);
  replay::FrameStoreOptions store;
  store.capacity = options_.replay_size;
  store.history = history;
  store.prediction_window = predictor_ ? predictor_->window() : 0;
  store.seed = derive_seed(options_.seed, "replay");
  replay_ = std::make_unique<replay::FrameStore>(store);
  if (options_.demo_share > 0.0) {
    replay::FrameStoreOptions demo = store;
    demo.capacity = std::max(options_.demo_capacity, 2L);
    demo.seed = derive_seed(options_.seed, "demo_replay");
    demo_replay_ = std::make_unique<replay::FrameStore>(demo);
  }
  cost_limit_ = algo.episode_cost_limit > 0.0
                    ? per_step_cost_limit(algo.episode_cost_limit, algo.gamma,
                                          static_cast<long>(std::lround(options_.episode_steps)))
                    : algo.cost_limit;

  // Head, actor, twin Q and beta, then the cost critic, from the "torch" seed in this order.
  torch::manual_seed(derive_seed(options_.seed, "torch"));
  const int64_t context_features = state_encoder_->context_features();
  const int path_count = features::state_path_features(options_.features.leader);
  path_scales_ = torch::ones({path_count});
  for (int k = 0; k < path_count; ++k) {
    if (k >= features::kLeaderOffset)
      path_scales_[k] = kLeaderFeatureScales[k - features::kLeaderOffset];
    else if (model.scale_inputs)
      path_scales_[k] = kPathFeatureScales[k];
  }
  const int64_t state_dim = model.fusion_dim + path_count;
  if (model.head == HeadKind::maxpool) {
    maxpool_head = modules::MaxPoolHead(modules::MaxPoolHeadOptions()
                                            .in_features(context_features)
                                            .out_dim(model.fusion_dim)
                                            .hidden(model.maxpool_hidden));
  } else {
    dap_head = modules::FusionDapHead(modules::FusionDapHeadOptions()
                                          .z_dim(context_features)
                                          .out_dim(model.fusion_dim)
                                          .tau(model.dap_tau));
  }
  actor = modules::SquashedGaussianActor(modules::SquashedGaussianActorOptions(state_dim)
                                             .action_dim(replay::kActionCount)
                                             .hidden(model.actor_hidden)
                                             .state_dependent_std(model.state_dependent_std));
  q = modules::TwinQ(
      modules::CriticOptions(state_dim, replay::kActionCount).hidden(model.critic_hidden));
  q_target = clone_frozen(q);
  // beta = softplus(beta_raw) starts at init_entropy_weight: raw = softplus^-1(beta) = log(e^beta - 1).
  const double beta0 = algo.init_entropy_weight;
  if (!(beta0 > 0.0))
    throw ConfigError("algo.init_entropy_weight must be > 0 (got " + std::to_string(beta0) + ")");
  beta_raw = torch::full({}, std::log(std::expm1(beta0)), torch::kFloat32).requires_grad_(true);
  actor_optimizer_ =
      std::make_unique<torch::optim::Adam>(actor->parameters(), torch::optim::AdamOptions(algo.lr));
  beta_optimizer_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{beta_raw},
                                                         torch::optim::AdamOptions(algo.lr));
  if (algo.name != AlgoKind::sac && algo.cost_constraint) {
    cost_critic_ =
        std::make_unique<CostCritic>(state_dim, model, algo, cost_limit_, options_.episode_steps);
    cost = cost_critic_->cost;
    cost_target = cost_critic_->cost_target;
    kappa_raw = cost_critic_->kappa_raw;
  }
  critic_optimizer_ = std::make_unique<torch::optim::Adam>(
      concat(critic_parameters(), cost_parameters()), torch::optim::AdamOptions(algo.lr));
}

Wcsac::~Wcsac() = default;

int Wcsac::history() const { return state_encoder_->history(); }

std::string Wcsac::state_kind() const {
  if (encoder) return config::name_of(encoder->options.kind());
  return options_.model.encoder == EncoderKind::hmm ? "hmm" : "single_frame";
}

torch::Tensor Wcsac::policy_action(const std::vector<torch::Tensor>& in) {
  GIN_CHECK(in.size() == 5, "policy_action: 5 inputs expected, got " << in.size());
  if (options_.model.encoder == EncoderKind::hmm)
    throw Error("the HMM state is filtered in Eigen, outside torch: it cannot be traced");
  features::SocialGraphBatch graph;
  graph.nodes = in[0];
  graph.adjacency = in[1];
  graph.positions = in[2];
  graph.mask = in[3];
  graph.valid = in[3].select(1, in[3].size(1) - 1);  // as SocialGraph::valid
  const NodeContext context = state_encoder_->encode(graph, false);
  return actor->act_deterministic(state(context, in[4]));
}

std::vector<torch::nn::Module*> Wcsac::policy_modules() const {
  std::vector<torch::nn::Module*> out{actor.ptr().get()};
  if (maxpool_head) out.push_back(maxpool_head.ptr().get());
  if (dap_head) out.push_back(dap_head.ptr().get());
  if (encoder) out.push_back(encoder.ptr().get());
  if (decoder) out.push_back(decoder.ptr().get());
  return out;
}

std::vector<torch::Tensor> Wcsac::critic_parameters() const {
  auto params =
      concat(q->parameters(), maxpool_head ? maxpool_head->parameters() : dap_head->parameters());
  return concat(params, state_encoder_->critic_parameters());
}

std::vector<torch::Tensor> Wcsac::cost_parameters() const {
  return cost_critic_ ? cost_critic_->parameters() : std::vector<torch::Tensor>{};
}

void Wcsac::set_learning_rates(double lr) {
  for (torch::optim::Adam* opt :
       {actor_optimizer_.get(), critic_optimizer_.get(), beta_optimizer_.get()})
    set_learning_rate(*opt, lr);
}

torch::Tensor Wcsac::state(const NodeContext& context, const torch::Tensor& path) {
  const torch::Tensor pooled =
      maxpool_head ? maxpool_head->forward(context.features, context.mask)
                   : dap_head->forward(context.features, context.positions, context.mask);
  const torch::Tensor read = path.narrow(1, 0, path_scales_.size(0));
  return torch::cat({pooled, read * path_scales_}, 1);
}

// ---------------------------------------------------------------------------------------------
// Acting

std::vector<ActResult> Wcsac::act(const std::vector<ActInput>& inputs, ActMode mode) {
  const auto k = static_cast<int64_t>(inputs.size());
  std::vector<ActResult> results(inputs.size());
  if (inputs.empty()) return results;
  const int history = state_encoder_->history();
  // FrameWindow points into the frame vectors: they live until the graph is built.
  std::vector<std::vector<const Frame*>> frames;
  frames.reserve(inputs.size());
  std::vector<features::FrameWindow> windows;
  windows.reserve(inputs.size());
  bool record = false;
  for (const ActInput& in : inputs) {
    GIN_CHECK(in.frame && in.path && in.state, "act: an input without frame, path or state");
    frames.push_back(in.state->push(*in.frame, history));
    windows.push_back(features::FrameWindow::of(frames.back()));
    record = record || in.state->records_prediction();
  }
  record = record && state_encoder_->social_context();

  torch::NoGradGuard no_grad;
  const auto& algo = options_.algo;
  const bool aux_active = algo.aux_cost && env_steps_ >= algo.aux_cost_start;
  NodeContext context;
  if (mode != ActMode::kUniform || aux_active) {
    const features::SocialGraphBatch graph = state_graph_->build_batch(windows);
    context = state_encoder_->encode(graph, false);
    const bool hazard = aux_active && predictor_;
    torch::Tensor predicted;  // [K, N, T, 2] in the ego frame of each row's step
    if (predictor_ && (hazard || record)) predicted = predictor_->rollout(context, graph);
    for (int64_t i = 0; i < k; ++i) {
      if (hazard)
        results[i].hazard = predicted_hazard(*inputs[i].frame, predicted[i], graph.valid[i],
                                             graph.ids[i], options_.features);
      if (record && inputs[i].state->records_prediction())
        results[i].prediction =
            acting_prediction(graph, context.features, predicted, i, options_.features.horizon);
    }
  }
  for (ActResult& r : results) r.aux_cost = r.hazard ? algo.aux_cost_value : 0.0;
  torch::Tensor actions;  // [K, A]
  if (mode == ActMode::kUniform) {
    std::vector<torch::Tensor> rows;
    for (int64_t i = 0; i < k; ++i)
      rows.push_back(torch::rand({replay::kActionCount}, explore_generator_) * 2.0 - 1.0);
    actions = torch::stack(rows);
  } else {
    torch::Tensor p = torch::empty({k, replay::kPathFeatureCount});
    auto pa = p.accessor<float, 2>();
    for (int64_t i = 0; i < k; ++i)
      for (int j = 0; j < replay::kPathFeatureCount; ++j) pa[i][j] = (*inputs[i].path)[j];
    const torch::Tensor s = state(context, p);
    actions = mode == ActMode::kDeterministic ? actor->act_deterministic(s)
                                              : actor->forward(s, false, explore_generator_).action;
  }
  actions = actions.contiguous();
  const auto a = actions.accessor<float, 2>();
  for (int64_t i = 0; i < k; ++i)
    for (int j = 0; j < replay::kActionCount; ++j) results[i].action[j] = a[i][j];
  return results;
}

void Wcsac::observe(const Transition& t) {
  // The replay keeps every step; the demonstration store (if any) the expert's too.
  for (replay::FrameStore* store : {replay_.get(), t.demonstration ? demo_replay_.get() : nullptr})
    if (store)
      store->add(t.frame, t.path, t.action, t.reward, t.cost + t.aux_cost, t.terminated,
                 t.truncated, t.next_frame, t.next_path);
  if (cost_critic_)
    cost_critic_->observe_cost(t.env, t.cost + t.aux_cost, t.terminated || t.truncated);
  ++env_steps_;
}

// ---------------------------------------------------------------------------------------------
// Learning

replay::SampledBatch Wcsac::sample_batch() {
  const int size = options_.algo.batch_size;
  if (!demo_replay_ || demo_replay_->transitions() == 0) return replay_->sample(size);
  // At least one sample from each store; a batch of one comes from the demonstrations.
  const int demos = std::clamp(static_cast<int>(std::lround(options_.demo_share * size)), 1,
                               std::max(size - 1, 1));
  if (demos == size) return demo_replay_->sample(size);
  return replay::concat_batches(demo_replay_->sample(demos), replay_->sample(size - demos));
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
  const auto out = actor->forward(s, true);
  const torch::Tensor mse = F::mse_loss(out.action, batch.action);
  const torch::Tensor u = torch::atanh(batch.action.clamp(-kCloneActionBound, kCloneActionBound));
  const torch::Tensor spread = -modules::squashed_gaussian_log_prob(
                                    u, out.mean.detach(), actor->log_std(actor->trunk->forward(s)))
                                    .mean();
  const torch::Tensor loss = mse + spread;
  const std::vector<torch::Tensor> params = concat(
      actor->parameters(), maxpool_head ? maxpool_head->parameters() : dap_head->parameters());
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
  const auto next = actor->forward(b.next_state, false, explore_generator_);
  b.next_action = next.action;
  const auto target = q_target->forward(b.next_state, b.next_action);
  // Only a true end stops the bootstrap: a time-limit truncation bootstraps through s'.
  b.q_target = soft_q_target(batch.reward, batch.terminated, options_.algo.gamma, target.q1,
                             target.q2, next.log_prob, beta);
  return b;
}

CriticTargets Wcsac::critic_targets(const replay::SampledBatch& batch) {
  torch::NoGradGuard no_grad;
  UpdateStats unused;
  const auto [context, next_context] = batch_contexts(batch, unused);
  const Bootstrap next = bootstrap(next_context, batch, F::softplus(beta_raw).detach());
  CriticTargets t;
  t.q = next.q_target;
  if (cost_critic_) {
    const torch::Tensor s = state(context, batch.path_features);
    std::tie(t.cost_mean, t.cost_variance) = cost_critic_->targets(
        cost->forward(s, batch.action).mean, next.next_state, next.next_action, batch);
  }
  return t;
}

std::pair<double, double> Wcsac::evaluate_prediction(const replay::SampledBatch& batch) {
  GIN_CHECK(predictor_, "evaluate_prediction: this agent has no trained predictor");
  return predictor_->evaluate(batch);
}

UpdateStats Wcsac::update(const replay::SampledBatch& batch) {
  GIN_CHECK(batch.size() > 0, "update needs a non-empty batch");
  const auto& algo = options_.algo;
  UpdateStats stats;
  stats.lr = linear_lr(env_steps_, algo.lr, algo.lr_final, algo.lr_decay_steps);
  set_learning_rates(stats.lr);

  // updates_ counts the updates before this one, and is checkpointed: a resumed run keeps
  // the same cadence.
  if (predictor_ && updates_ % options_.algo.prediction_every == 0)
    predictor_->update(batch, stats.lr, stats);

  auto [context, next_context] = batch_contexts(batch, stats);
  const auto t_rl = Clock::now();
  const torch::Tensor beta = F::softplus(beta_raw).detach();

  // Critic step: Q, the head (the encoder with rl_grad_to_encoder) and the cost critic. In the
  // critic warm-up (train.critic_warmup) the head stays as the clone left it: the actor reads
  // its output, and would otherwise see its input change while it may not follow.
  const bool warmup = updates_ < options_.critic_warmup;
  const Bootstrap next = bootstrap(next_context, batch, beta);
  const torch::Tensor s =
      warmup ? state(context, batch.path_features).detach() : state(context, batch.path_features);
  const auto qs = q->forward(s, batch.action);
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

  // Actor step on the detached state; in the critic warm-up (train.critic_warmup) the actor,
  // the entropy weight and the multiplier wait.
  const torch::Tensor s_detached = s.detach();
  if (warmup) {
    torch::NoGradGuard no_grad;
    stats.entropy = -actor->forward(s_detached, false, explore_generator_).log_prob.mean().item<double>();
  } else {
    const auto pi = actor->forward(s_detached, false, explore_generator_);
    const auto q_pi = q->forward(s_detached, pi.action);
    torch::Tensor actor_loss = (beta * pi.log_prob - torch::min(q_pi.q1, q_pi.q2)).mean();
    if (cost_critic_) {
      // The multiplier steps after the critic, before the actor reads it (the updated weight).
      const torch::Tensor cvar_policy = cost_critic_->cvar_of(s_detached, pi.action);
      cost_critic_->step_multiplier(cvar_policy, stats);
      actor_loss = actor_loss + cost_critic_->actor_term(cvar_policy, stats);
    }
    actor_optimizer_->zero_grad();
    actor_loss.backward();
    stats.actor_grad_norm = clip_gradients(actor->parameters(), algo.grad_clip);
    actor_optimizer_->step();

    // Entropy weight (target -|A|).
    const double target_entropy = kTargetEntropyPerDimension * replay::kActionCount;
    const torch::Tensor entropy_loss =
        -(F::softplus(beta_raw) * (pi.log_prob.detach() + target_entropy)).mean();
    beta_optimizer_->zero_grad();
    entropy_loss.backward();
    beta_optimizer_->step();
    stats.actor_loss = actor_loss.item<double>();
    stats.entropy_loss = entropy_loss.item<double>();
    stats.entropy = -pi.log_prob.mean().item<double>();
    check_finite(stats.actor_loss, "actor loss");
  }

  polyak_update(*q_target, *q, algo.polyak_tau);
  if (cost_critic_) cost_critic_->update_target(algo.polyak_tau);
  ++updates_;

  stats.q_loss = q_loss.item<double>();
  stats.q_mean = qs.q1.mean().item<double>();
  stats.beta = F::softplus(beta_raw).item<double>();
  stats.rl_ms = ms_since(t_rl);
  check_finite(stats.q_loss, "Q loss");
  return stats;
}

// ---------------------------------------------------------------------------------------------
// Checkpoints (the keys of the former Sac / Wcsac / Gin classes: their checkpoints load)

void Wcsac::save(const std::string& dir, bool with_replay) const {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw CheckpointError(dir + ": cannot create checkpoint directory: " + ec.message());
  torch::serialize::OutputArchive archive;
  archive.write("algorithm", name_tensor(name()));
  write_module(archive, "actor", *actor);
  write_module(archive, "q", *q);
  write_module(archive, "q_target", *q_target);
  if (maxpool_head) write_module(archive, "maxpool_head", *maxpool_head);
  if (dap_head) write_module(archive, "dap_head", *dap_head);
  archive.write("beta_raw", beta_raw.detach());
  write_optimizer(archive, "actor_optimizer", *actor_optimizer_);
  write_optimizer(archive, "critic_optimizer", *critic_optimizer_);
  write_optimizer(archive, "beta_optimizer", *beta_optimizer_);
  write_scalar(archive, "env_steps", static_cast<double>(env_steps_));
  write_scalar(archive, "updates", static_cast<double>(updates_));
  write_generator(archive, "explore_generator", explore_generator_);
  state_encoder_->save(archive);
  if (decoder) write_module(archive, "decoder", *decoder);
  if (cost_critic_) cost_critic_->save(archive);
  if (predictor_) predictor_->save(archive);
  const std::string path = dir + "/agent.pt";
  // Serialise into memory first: torch's file writer finishes the zip in its destructor and a
  // failed write there (disk full) terminates the process instead of throwing.
  std::ostringstream bytes;
  archive.save_to(bytes);
  try {
    io::write_file_atomic(path, bytes.str());
  } catch (const Error& e) {
    throw CheckpointError(path + ": cannot write the agent: " + e.what());
  }
  if (with_replay) replay_->save(dir + "/replay.bin");
  if (with_replay && demo_replay_) demo_replay_->save(dir + "/demo_replay.bin");
}

void Wcsac::load(const std::string& dir) {
  const std::string path = dir + "/agent.pt";
  if (!std::filesystem::exists(path)) throw CheckpointError(path + ": no agent checkpoint");
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    torch::Tensor algorithm;
    archive.read("algorithm", algorithm);
    if (!torch::equal(algorithm, name_tensor(name())))
      throw CheckpointError(path + ": checkpoint was written by another algorithm than " + name());
    load_module_checked(archive, "actor", *actor);
    load_module_checked(archive, "q", *q);
    load_module_checked(archive, "q_target", *q_target);
    if (maxpool_head) load_module_checked(archive, "maxpool_head", *maxpool_head);
    if (dap_head) load_module_checked(archive, "dap_head", *dap_head);
    read_into(archive, "beta_raw", beta_raw);
    read_optimizer(archive, "actor_optimizer", *actor_optimizer_);
    read_optimizer(archive, "critic_optimizer", *critic_optimizer_);
    read_optimizer(archive, "beta_optimizer", *beta_optimizer_);
    env_steps_ = static_cast<long>(read_scalar(archive, "env_steps"));
    updates_ = static_cast<long>(read_scalar(archive, "updates"));
    read_generator(archive, "explore_generator", explore_generator_);
    state_encoder_->load(archive);
    if (decoder) load_module_checked(archive, "decoder", *decoder);
    if (cost_critic_) cost_critic_->load(archive);
    if (predictor_) predictor_->load(archive);
  } catch (const CheckpointError& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw CheckpointError(path + ": " + what);
  } catch (const c10::Error& e) {
    throw CheckpointError(path +
                          ": cannot restore the agent (truncated, corrupted, or another "
                          "configuration): " +
                          e.what_without_backtrace());
  } catch (const std::exception& e) {
    throw CheckpointError(
        path + ": cannot restore the agent (does the configuration match?): " + e.what());
  }
  const std::string replay_path = dir + "/replay.bin";
  if (std::filesystem::exists(replay_path)) replay_->load(replay_path);
  const std::string demo_path = dir + "/demo_replay.bin";
  if (demo_replay_ && std::filesystem::exists(demo_path)) demo_replay_->load(demo_path);
}

}  // namespace gin::algos
