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
#include "gin/options/compositions.h"
#include "gin/seed.h"

namespace gin::algos {
namespace {

torch::Tensor name_tensor(const std::string& name) {
  std::vector<int64_t> chars(name.begin(), name.end());
  return torch::tensor(chars);
}

/// The composition's name (gin/options/compositions.h); throws ConfigError for a pair the table
/// does not have (the configuration reader refuses those; options built in code land here).
std::string composition_name(const AgentOptions& o) {
  const char* name = gin::composition_name(o.algo.name, o.model.encoder);
  if (name == nullptr)
    throw ConfigError("model.encoder: " +
                      composition_problem(o.algo.name, o.model.encoder).encoder_message);
  return name;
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
  const int history = single_frame_state(algo.name) ? 1 : options_.features.history;

  // The state encoder (and, for GIN, the predictor sharing its encoder).
  modules::ContextEncoder encoder{nullptr};
  modules::TrajectoryDecoder decoder{nullptr};
  if (single_frame_state(algo.name)) {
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
  const int path_count = features::state_path_features(options_.features.leader);
  path_scales_ = torch::ones({path_count});
  for (int k = 0; k < path_count; ++k) {
    if (k >= features::kLeaderOffset)
      path_scales_[k] = kLeaderFeatureScales[k - features::kLeaderOffset];
    else if (model.scale_inputs)
      path_scales_[k] = kPathFeatureScales[k];
  }
  NetworkShapes shapes;
  shapes.context_features = state_encoder_->context_features();
  shapes.state_dim = model.fusion_dim + path_count;
  shapes.cost_critic = algo.name != AlgoKind::sac && algo.cost_constraint;
  networks = AgentNetworks(model, algo, shapes, encoder, decoder);
  actor_optimizer_ = std::make_unique<torch::optim::Adam>(networks->actor->parameters(),
                                                          torch::optim::AdamOptions(algo.lr));
  beta_optimizer_ = std::make_unique<torch::optim::Adam>(
      std::vector<torch::Tensor>{networks->beta_raw}, torch::optim::AdamOptions(algo.lr));
  if (shapes.cost_critic)
    cost_critic_ =
        std::make_unique<CostCritic>(networks, algo, cost_limit_, options_.episode_steps);
  critic_optimizer_ = std::make_unique<torch::optim::Adam>(
      concat(critic_parameters(), cost_parameters()), torch::optim::AdamOptions(algo.lr));
}

Wcsac::~Wcsac() = default;

int Wcsac::history() const { return state_encoder_->history(); }

std::string Wcsac::state_kind() const {
  if (networks->encoder) return config::name_of(networks->encoder->options.kind());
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
  return networks->actor->act_deterministic(state(context, in[4]));
}

std::vector<torch::Tensor> Wcsac::critic_parameters() const {
  return concat(concat(networks->q->parameters(), networks->head_parameters()),
                state_encoder_->critic_parameters());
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
  const torch::Tensor pooled = networks->pool(context.features, context.positions, context.mask);
  const torch::Tensor read = path.narrow(1, 0, path_scales_.size(0));
  return torch::cat({pooled, read * path_scales_}, 1);
}

// ---------------------------------------------------------------------------------------------
// Acting

ActResult Wcsac::act(ActingState& state, const Frame& frame, const replay::PathFeatures& path,
                     ActMode mode) {
  return std::move(act({ActInput{&frame, &path, &state}}, mode).front());
}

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
    actions = mode == ActMode::kDeterministic ? networks->actor->act_deterministic(s)
                                              : networks->actor->forward(s, false, explore_generator_).action;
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
// Checkpoints: agent.pt holds the networks under their names (algos/agent_networks.h), the
// optimisers, the counters, the generators and the components' state.

void Wcsac::save(const std::string& dir, bool with_replay) const {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw CheckpointError(dir + ": cannot create checkpoint directory: " + ec.message());
  torch::serialize::OutputArchive archive;
  archive.write("algorithm", name_tensor(name()));
  networks->save_to(archive);
  write_optimizer(archive, "actor_optimizer", *actor_optimizer_);
  write_optimizer(archive, "critic_optimizer", *critic_optimizer_);
  write_optimizer(archive, "beta_optimizer", *beta_optimizer_);
  write_scalar(archive, "env_steps", static_cast<double>(env_steps_));
  write_scalar(archive, "updates", static_cast<double>(updates_));
  write_generator(archive, "explore_generator", explore_generator_);
  state_encoder_->save(archive);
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
    networks->load_from(archive);
    read_optimizer(archive, "actor_optimizer", *actor_optimizer_);
    read_optimizer(archive, "critic_optimizer", *critic_optimizer_);
    read_optimizer(archive, "beta_optimizer", *beta_optimizer_);
    env_steps_ = static_cast<long>(read_scalar(archive, "env_steps"));
    updates_ = static_cast<long>(read_scalar(archive, "updates"));
    read_generator(archive, "explore_generator", explore_generator_);
    state_encoder_->load(archive);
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
