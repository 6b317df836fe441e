#include "algos/sac.h"

#include <map>
#include <sstream>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "algos/wcsac_math.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin/io/atomic_file.h"
#include "gin/geometry/hazard.h"
#include "gin/seed.h"

namespace gin::algos {
namespace {

using Clock = std::chrono::steady_clock;
namespace F = torch::nn::functional;

/// Channels 0..8 of the single-frame graph (x, y, cos, sin, vx, vy, ax, ay, yaw rate).
constexpr int64_t kBaselineFeatures = 9;
/// Target entropy per action dimension (SAC: -|A|).
constexpr double kTargetEntropyPerDimension = -1.0;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

at::Generator seeded_generator(std::uint64_t seed) {
  return at::make_generator<at::CPUGeneratorImpl>(seed);
}

std::vector<features::FrameWindow> windows_of(const std::vector<std::vector<const Frame*>>& w) {
  std::vector<features::FrameWindow> out;
  out.reserve(w.size());
  for (const auto& frames : w) out.push_back(features::FrameWindow::of(frames));
  return out;
}

void check_finite(double value, const char* what) {
  if (!std::isfinite(value)) throw NumericalError(std::string("non-finite ") + what);
}

template <class M>
M clone_frozen(const M& module) {
  using Impl = typename M::Impl;
  M copy(std::dynamic_pointer_cast<Impl>(module->clone()));
  for (auto& p : copy->parameters()) p.set_requires_grad(false);
  return copy;
}

void write_module(torch::serialize::OutputArchive& archive, const std::string& key,
                  const torch::nn::Module& module) {
  torch::serialize::OutputArchive sub;
  module.save(sub);
  archive.write(key, sub);
}
void read_module(torch::serialize::InputArchive& archive, const std::string& key,
                 torch::nn::Module& module) {
  torch::serialize::InputArchive sub;
  archive.read(key, sub);
  // Module::load replaces each tensor (set_) whatever its shape: compare shapes afterwards and
  // name every tensor whose checkpoint shape differs from the configuration's.
  std::vector<std::pair<std::string, std::vector<int64_t>>> expected;
  for (const auto& p : module.named_parameters()) expected.emplace_back(p.key(), p.value().sizes().vec());
  for (const auto& b : module.named_buffers()) expected.emplace_back(b.key(), b.value().sizes().vec());
  module.load(sub);
  std::string mismatches;
  std::map<std::string, torch::Tensor> loaded;
  for (const auto& p : module.named_parameters()) loaded[p.key()] = p.value();
  for (const auto& b : module.named_buffers()) loaded[b.key()] = b.value();
  for (const auto& [name, shape] : expected) {
    const auto got = loaded[name].sizes().vec();
    if (got == shape) continue;
    mismatches += (mismatches.empty() ? "" : "; ") + key + "." + name + ": checkpoint " +
                  c10::str(c10::IntArrayRef(got)) + " vs configuration " +
                  c10::str(c10::IntArrayRef(shape));
  }
  if (!mismatches.empty())
    throw CheckpointError("checkpoint does not match the configuration: " + mismatches);
}
template <class O>
void write_optimizer(torch::serialize::OutputArchive& archive, const std::string& key, const O& opt) {
  torch::serialize::OutputArchive sub;
  opt.save(sub);
  archive.write(key, sub);
}
template <class O>
void read_optimizer(torch::serialize::InputArchive& archive, const std::string& key, O& opt) {
  torch::serialize::InputArchive sub;
  archive.read(key, sub);
  opt.load(sub);
}
void write_scalar(torch::serialize::OutputArchive& archive, const std::string& key, double v) {
  archive.write(key, torch::tensor(v, torch::kFloat64));
}
double read_scalar(torch::serialize::InputArchive& archive, const std::string& key) {
  torch::Tensor t;
  archive.read(key, t);
  return t.item<double>();
}
void read_into(torch::serialize::InputArchive& archive, const std::string& key, torch::Tensor& t) {
  torch::Tensor v;
  archive.read(key, v);
  torch::NoGradGuard no_grad;
  t.copy_(v);
}

torch::Tensor name_tensor(const std::string& name) {
  std::vector<int64_t> chars(name.begin(), name.end());
  return torch::tensor(chars);
}

std::vector<torch::Tensor> concat(std::vector<torch::Tensor> a, const std::vector<torch::Tensor>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

void load_module_checked(torch::serialize::InputArchive& archive, const std::string& key,
                         torch::nn::Module& module) {
  read_module(archive, key, module);
}

// ---------------------------------------------------------------------------------------------
// Sac

Sac::Sac(const AgentOptions& options) : Sac(options, 1, 0) {
  build(kBaselineFeatures);
  finish_build();
}

Sac::Sac(const AgentOptions& options, int history, int prediction_window)
    : options_(options), history_(history), prediction_window_(prediction_window),
      explore_generator_(seeded_generator(derive_seed(options.seed, "explore"))) {
  FeatureOptions state_features = options_.features;
  state_features.history = history_;
  state_graph_ = std::make_unique<features::SocialGraphBuilder>(state_features);
  replay::FrameStoreOptions store;
  store.capacity = options_.replay_size;
  store.history = history_;
  store.prediction_window = prediction_window_;
  store.seed = derive_seed(options_.seed, "replay");
  replay_ = std::make_unique<replay::FrameStore>(store);
  const auto& algo = options_.algo;
  cost_limit_ = algo.episode_cost_limit > 0.0
                    ? per_step_cost_limit(algo.episode_cost_limit, algo.gamma,
                                          static_cast<long>(std::lround(options_.episode_steps)))
                    : algo.cost_limit;
}

void Sac::build(int64_t context_features) {
  const auto& m = options_.model;
  torch::manual_seed(derive_seed(options_.seed, "torch"));
  const int64_t state_dim = m.fusion_dim + replay::kPathFeatureCount;
  if (m.head == "maxpool") {
    maxpool_head = modules::MaxPoolHead(
        modules::MaxPoolHeadOptions().in_features(context_features).out_dim(m.fusion_dim));
  } else {
    dap_head = modules::FusionDapHead(
        modules::FusionDapHeadOptions().z_dim(context_features).out_dim(m.fusion_dim).tau(m.dap_tau));
  }
  actor = modules::SquashedGaussianActor(modules::SquashedGaussianActorOptions(state_dim)
                                             .action_dim(replay::kActionCount)
                                             .hidden(m.actor_hidden)
                                             .state_dependent_std(m.state_dependent_std));
  q = modules::TwinQ(modules::CriticOptions(state_dim, replay::kActionCount).hidden(m.critic_hidden));
  q_target = clone_frozen(q);
  // beta = softplus(beta_raw) starts at init_entropy_weight: raw = softplus^-1(beta) = log(e^beta - 1).
  const double beta0 = options_.algo.init_entropy_weight;
  if (!(beta0 > 0.0)) throw ConfigError("algo.init_entropy_weight must be > 0 (got " + std::to_string(beta0) + ")");
  beta_raw = torch::full({}, std::log(std::expm1(beta0)), torch::kFloat32).requires_grad_(true);
  const double lr = options_.algo.lr;
  actor_optimizer_ = std::make_unique<torch::optim::Adam>(actor->parameters(), torch::optim::AdamOptions(lr));
  beta_optimizer_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{beta_raw},
                                                         torch::optim::AdamOptions(lr));
}

void Sac::finish_build() {
  critic_optimizer_ = std::make_unique<torch::optim::Adam>(
      concat(critic_parameters(), cost_parameters()), torch::optim::AdamOptions(options_.algo.lr));
}

std::vector<torch::Tensor> Sac::critic_parameters() const {
  auto params = q->parameters();
  const auto head = maxpool_head ? maxpool_head->parameters() : dap_head->parameters();
  return concat(params, head);
}

void Sac::set_learning_rates(double lr) {
  for (torch::optim::Adam* opt : {actor_optimizer_.get(), critic_optimizer_.get(), beta_optimizer_.get()})
    for (auto& group : opt->param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

torch::Tensor Sac::state(const NodeContext& context, const torch::Tensor& path) {
  const torch::Tensor pooled = maxpool_head ? maxpool_head->forward(context.features, context.mask)
                                            : dap_head->forward(context.features, context.positions, context.mask);
  return torch::cat({pooled, path}, 1);
}

NodeContext Sac::contexts(const std::vector<features::FrameWindow>& windows, bool grad) {
  const auto graph = state_graph_->build_batch(windows);
  using torch::indexing::Slice;
  // nodes [B, C, 1, N] -> the 9 features of each vehicle [B, N, 9].
  NodeContext c;
  c.features = graph.nodes.index({Slice(), Slice(0, kBaselineFeatures), 0}).permute({0, 2, 1}).contiguous();
  c.positions = graph.positions;
  c.mask = graph.valid;
  return c;
}

std::pair<NodeContext, NodeContext> Sac::batch_contexts(const replay::SampledBatch& batch,
                                                        UpdateStats& stats) {
  const auto t0 = Clock::now();
  auto all = windows_of(batch.state_windows);
  const auto next = windows_of(batch.next_state_windows);
  all.insert(all.end(), next.begin(), next.end());
  const NodeContext both = contexts(all, false);
  const int64_t b = static_cast<int64_t>(batch.size());
  auto split = [&](int64_t from) {
    return NodeContext{both.features.narrow(0, from, b), both.positions.narrow(0, from, b),
                       both.mask.narrow(0, from, b)};
  };
  stats.graph_ms += ms_since(t0);
  return {split(0), split(b)};
}

std::vector<ActResult> Sac::act(const std::vector<ActInput>& inputs, ActMode mode) {
  const auto k = static_cast<int64_t>(inputs.size());
  std::vector<ActResult> results(inputs.size());
  if (inputs.empty()) return results;
  // FrameWindow points into the frame vectors: they live until the graph is built.
  std::vector<std::vector<const Frame*>> frames;
  frames.reserve(inputs.size());
  std::vector<features::FrameWindow> windows;
  windows.reserve(inputs.size());
  for (const ActInput& in : inputs) {
    GIN_CHECK(in.frame && in.path && in.state, "act: an input without frame, path or state");
    frames.push_back(in.state->push(*in.frame, history_));
    windows.push_back(features::FrameWindow::of(frames.back()));
  }

  torch::NoGradGuard no_grad;
  const auto& algo = options_.algo;
  const bool aux_active = algo.aux_cost && env_steps_ >= algo.aux_cost_start;
  NodeContext context;
  if (mode != ActMode::kUniform || aux_active) {
    context = contexts(windows, false);
    acting_outputs(inputs, aux_active, results);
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

void Sac::observe(const Transition& t) {
  replay_->add(t.frame, t.path, t.action, t.reward, t.cost + t.aux_cost, t.terminated,
               t.truncated, t.next_frame, t.next_path);
  ++env_steps_;
}

UpdateStats Sac::update() {
  const auto t0 = Clock::now();
  const auto batch = replay_->sample(options_.algo.batch_size);
  const double sample_ms = ms_since(t0);
  UpdateStats stats = update(batch);
  stats.sample_ms = sample_ms;
  return stats;
}

Sac::Bootstrap Sac::bootstrap(const NodeContext& next_context, const replay::SampledBatch& batch,
                              const torch::Tensor& beta) {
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

CriticTargets Sac::critic_targets(const replay::SampledBatch& batch) {
  torch::NoGradGuard no_grad;
  UpdateStats unused;
  const auto [context, next_context] = batch_contexts(batch, unused);
  const Bootstrap next = bootstrap(next_context, batch, F::softplus(beta_raw).detach());
  CriticTargets t;
  t.q = next.q_target;
  const auto cost = cost_targets(state(context, batch.path_features), next, batch);
  t.cost_mean = cost.first;
  t.cost_variance = cost.second;
  return t;
}

std::pair<torch::Tensor, torch::Tensor> Sac::cost_targets(const torch::Tensor&, const Bootstrap&,
                                                          const replay::SampledBatch&) {
  return {};
}

torch::Tensor Sac::cost_critic_loss(const torch::Tensor&, const Bootstrap&,
                                    const replay::SampledBatch&, UpdateStats&) {
  return {};
}
torch::Tensor Sac::actor_cost_term(const torch::Tensor&, const torch::Tensor&, UpdateStats&) {
  return {};
}

UpdateStats Sac::update(const replay::SampledBatch& batch) {
  GIN_CHECK(batch.size() > 0, "update needs a non-empty batch");
  const auto& algo = options_.algo;
  UpdateStats stats;
  stats.lr = linear_lr(env_steps_, algo.lr, algo.lr_final, algo.lr_decay_steps);
  set_learning_rates(stats.lr);

  pre_rl_update(batch, stats);

  auto [context, next_context] = batch_contexts(batch, stats);
  const auto t_rl = Clock::now();
  const torch::Tensor beta = F::softplus(beta_raw).detach();

  // Critic step (Q, the head, and the cost critic through the hook).
  const Bootstrap next = bootstrap(next_context, batch, beta);
  const torch::Tensor s = state(context, batch.path_features);
  const auto qs = q->forward(s, batch.action);
  const torch::Tensor q_loss = F::mse_loss(qs.q1, next.q_target) + F::mse_loss(qs.q2, next.q_target);
  const torch::Tensor cost_loss = cost_critic_loss(s, next, batch, stats);
  const torch::Tensor critic_loss = cost_loss.defined() ? q_loss + cost_loss : q_loss;
  critic_optimizer_->zero_grad();
  critic_loss.backward();
  stats.critic_grad_norm = clip_gradients(critic_parameters(), algo.grad_clip);
  stats.cost_grad_norm = clip_gradients(cost_parameters(), algo.grad_clip);
  critic_optimizer_->step();
  after_critic_step(stats);

  // Actor step on the detached state.
  const torch::Tensor s_detached = s.detach();
  const auto pi = actor->forward(s_detached, false, explore_generator_);
  const auto q_pi = q->forward(s_detached, pi.action);
  torch::Tensor actor_loss = (beta * pi.log_prob - torch::min(q_pi.q1, q_pi.q2)).mean();
  const torch::Tensor cost_term = actor_cost_term(s_detached, pi.action, stats);
  if (cost_term.defined()) actor_loss = actor_loss + cost_term;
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

  polyak_update(*q_target, *q, algo.polyak_tau);
  after_update();
  ++updates_;

  stats.q_loss = q_loss.item<double>();
  stats.actor_loss = actor_loss.item<double>();
  stats.entropy_loss = entropy_loss.item<double>();
  stats.q_mean = qs.q1.mean().item<double>();
  stats.entropy = -pi.log_prob.mean().item<double>();
  stats.beta = F::softplus(beta_raw).item<double>();
  stats.rl_ms = ms_since(t_rl);
  check_finite(stats.q_loss, "Q loss");
  check_finite(stats.actor_loss, "actor loss");
  return stats;
}

void Sac::save(const std::string& dir, bool with_replay) const {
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
  archive.write("explore_generator", explore_generator_.get_state());
  save_extra(archive);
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
}

void Sac::load(const std::string& dir) {
  const std::string path = dir + "/agent.pt";
  if (!std::filesystem::exists(path)) throw CheckpointError(path + ": no agent checkpoint");
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    torch::Tensor algorithm;
    archive.read("algorithm", algorithm);
    if (!torch::equal(algorithm, name_tensor(name())))
      throw CheckpointError(path + ": checkpoint was written by another algorithm than " + name());
    read_module(archive, "actor", *actor);
    read_module(archive, "q", *q);
    read_module(archive, "q_target", *q_target);
    if (maxpool_head) read_module(archive, "maxpool_head", *maxpool_head);
    if (dap_head) read_module(archive, "dap_head", *dap_head);
    read_into(archive, "beta_raw", beta_raw);
    read_optimizer(archive, "actor_optimizer", *actor_optimizer_);
    read_optimizer(archive, "critic_optimizer", *critic_optimizer_);
    read_optimizer(archive, "beta_optimizer", *beta_optimizer_);
    env_steps_ = static_cast<long>(read_scalar(archive, "env_steps"));
    updates_ = static_cast<long>(read_scalar(archive, "updates"));
    torch::Tensor generator_state;
    archive.read("explore_generator", generator_state);
    explore_generator_.set_state(generator_state);
    load_extra(archive);
  } catch (const CheckpointError& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw CheckpointError(path + ": " + what);
  } catch (const c10::Error& e) {
    throw CheckpointError(path + ": cannot restore the agent (truncated, corrupted, or another "
                          "configuration): " + e.what_without_backtrace());
  } catch (const std::exception& e) {
    throw CheckpointError(path + ": cannot restore the agent (does the configuration match?): " +
                          e.what());
  }
  const std::string replay_path = dir + "/replay.bin";
  if (std::filesystem::exists(replay_path)) replay_->load(replay_path);
}

// ---------------------------------------------------------------------------------------------
// Wcsac

Wcsac::Wcsac(const AgentOptions& options) : Wcsac(options, 1, 0) {
  build(kBaselineFeatures);
  build_cost();
  finish_build();
}

Wcsac::Wcsac(const AgentOptions& options, int history, int prediction_window)
    : Sac(options, history, prediction_window),
      constrained_(options.algo.cost_constraint) {
  cvar_multiplier(options.algo.cvar_alpha);  // checks alpha in (0, 1) at construction
}

void Wcsac::build_cost() {
  const int64_t state_dim = options_.model.fusion_dim + replay::kPathFeatureCount;
  cost = modules::GaussianCostCritic(
      modules::CriticOptions(state_dim, replay::kActionCount).hidden(options_.model.critic_hidden));
  cost_target = clone_frozen(cost);
  kappa_raw = torch::zeros({}, torch::kFloat32).requires_grad_(true);
  kappa_optimizer_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{kappa_raw},
                                                          torch::optim::AdamOptions(options_.algo.lr));
}

std::vector<torch::Tensor> Wcsac::cost_parameters() const {
  return constrained_ ? cost->parameters() : std::vector<torch::Tensor>{};
}

std::pair<torch::Tensor, torch::Tensor> Wcsac::cost_targets(const torch::Tensor& s,
                                                            const Bootstrap& next,
                                                            const replay::SampledBatch& batch) {
  if (!constrained_) return {};
  torch::NoGradGuard no_grad;
  return cost_targets_given(cost->forward(s, batch.action).mean, next, batch);
}

std::pair<torch::Tensor, torch::Tensor> Wcsac::cost_targets_given(
    const torch::Tensor& current_mean, const Bootstrap& next, const replay::SampledBatch& batch) {
  torch::NoGradGuard no_grad;
  const double gamma = options_.algo.gamma;
  const auto target = cost_target->forward(next.next_state, next.next_action);
  return {cost_mean_target(batch.cost, target.mean, batch.terminated, gamma),
          cost_variance_target(batch.cost, current_mean.detach(), target.mean, target.variance,
                               batch.terminated, gamma)};
}

torch::Tensor Wcsac::cost_critic_loss(const torch::Tensor& s, const Bootstrap& next,
                                      const replay::SampledBatch& batch, UpdateStats& stats) {
  if (!constrained_) return {};
  const auto current = cost->forward(s, batch.action);
  const auto [mean_target, variance_target] = cost_targets_given(current.mean, next, batch);
  const torch::Tensor mean_loss = F::mse_loss(current.mean, mean_target);
  const torch::Tensor variance_loss = w2_variance_loss(current.variance, variance_target);
  cvar_buffer_ = cvar(current.mean, current.variance, options_.algo.cvar_alpha).detach();
  stats.has_cost = true;
  stats.cost_mean_loss = mean_loss.item<double>();
  stats.cost_variance_loss = variance_loss.item<double>();
  stats.qc_mean = current.mean.mean().item<double>();
  stats.vc_mean = current.variance.mean().item<double>();
  stats.cvar_mean = cvar_buffer_.mean().item<double>();
  return mean_loss + variance_loss;
}

void Wcsac::after_critic_step(UpdateStats& stats) {
  if (!constrained_) return;
  // Safety weight against the limit, on CVaR(s, a_buffer) (detached).
  const torch::Tensor loss = kappa_loss(F::softplus(kappa_raw), cost_limit_, cvar_buffer_);
  kappa_optimizer_->zero_grad();
  loss.backward();
  kappa_optimizer_->step();
  stats.kappa_loss = loss.item<double>();
  stats.kappa = F::softplus(kappa_raw).item<double>();
  stats.damp = damp_term(options_.algo.damp_scale, cost_limit_, cvar_buffer_);
}

torch::Tensor Wcsac::actor_cost_term(const torch::Tensor& s, const torch::Tensor& action,
                                     UpdateStats& stats) {
  if (!constrained_) return {};
  const auto c = cost->forward(s, action);
  const double kappa = F::softplus(kappa_raw).item<double>();
  return actor_cost_loss(kappa, stats.damp, cvar(c.mean, c.variance, options_.algo.cvar_alpha));
}

void Wcsac::after_update() {
  if (!constrained_) return;
  polyak_update(*cost_target, *cost, options_.algo.polyak_tau);
}

void Wcsac::set_learning_rates(double lr) {
  Sac::set_learning_rates(lr);
  for (auto& group : kappa_optimizer_->param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

void Wcsac::save_extra(torch::serialize::OutputArchive& archive) const {
  write_module(archive, "cost", *cost);
  write_module(archive, "cost_target", *cost_target);
  archive.write("kappa_raw", kappa_raw.detach());
  write_optimizer(archive, "kappa_optimizer", *kappa_optimizer_);
}

void Wcsac::load_extra(torch::serialize::InputArchive& archive) {
  read_module(archive, "cost", *cost);
  read_module(archive, "cost_target", *cost_target);
  read_into(archive, "kappa_raw", kappa_raw);
  read_optimizer(archive, "kappa_optimizer", *kappa_optimizer_);
}

}  // namespace gin::algos
