#include <chrono>
#include <cmath>

#include "algos/predicted_hazard.h"
#include "algos/predictor_training.h"
#include "algos/sac.h"
#include "algos/wcsac_math.h"
#include "gin/error.h"
#include "gin/seed.h"

namespace gin::algos {
namespace {

using Clock = std::chrono::steady_clock;
using torch::indexing::Slice;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool trains_prediction(const AgentOptions& o) {
  return o.algo.prediction && (o.model.encoder == "social" || o.model.encoder == "vgru");
}

}  // namespace

Gin::Gin(const AgentOptions& options)
    : Wcsac(options, options.features.history,
            trains_prediction(options) ? options.features.history + options.features.horizon : 0),
      prediction_generator_(at::make_generator<at::CPUGeneratorImpl>(derive_seed(options.seed, "prediction"))) {
  const auto& model = options_.model;
  if (model.encoder != "social" && model.encoder != "vgru" && model.encoder != "random_noise")
    throw ConfigError("model.encoder '" + model.encoder + "' cannot drive the gin agent online "
                      "(allowed: social, vgru, random_noise)");
  predicts_ = trains_prediction(options_);
  torch::manual_seed(derive_seed(options_.seed, "torch-encoder"));
  encoder = modules::ContextEncoder(modules::context_encoder_options(
      model, features::kNodeChannels, options_.features.hops, derive_seed(options_.seed, "noise")));
  decoder = modules::TrajectoryDecoder(modules::TrajectoryDecoderOptions()
                                           .gru_layers(model.gru_layers)
                                           .gru_hidden(model.gru_hidden)
                                           .dropout(model.decoder_dropout));
  encoder->eval();
  decoder->eval();
  // Start from an offline-trained predictor (gin pretrain) when one is named.
  if (!model.pretrained_encoder.empty())
    load_predictor_file(model.pretrained_encoder, encoder, decoder);
  if (predicts_) {
    prediction_graph_ = std::make_unique<features::SocialGraphBuilder>(options_.features);
    auto params = encoder->parameters();
    const auto dec = decoder->parameters();
    params.insert(params.end(), dec.begin(), dec.end());
    prediction_optimizer_ = std::make_unique<torch::optim::Adam>(
        params, torch::optim::AdamOptions(options_.algo.prediction_lr));
  }
  build(encoder->output_dim());
  build_cost();
  finish_build();
}

std::vector<torch::Tensor> Gin::critic_parameters() const {
  auto params = Sac::critic_parameters();
  if (options_.algo.rl_grad_to_encoder) {
    const auto enc = encoder->parameters();
    params.insert(params.end(), enc.begin(), enc.end());
  }
  return params;
}

NodeContext Gin::encode(const features::SocialGraphBatch& graph, bool grad) {
  const bool through = grad && options_.algo.rl_grad_to_encoder;
  c10::optional<torch::NoGradGuard> no_grad;
  if (!through) no_grad.emplace();
  last_encoding_ = encoder->forward(graph.nodes, graph.adjacency, graph.mask);
  NodeContext c;
  c.features = through ? last_encoding_.z : last_encoding_.z.detach();
  c.positions = graph.positions;
  c.mask = graph.valid;
  return c;
}

NodeContext Gin::contexts(const std::vector<features::FrameWindow>& windows, bool grad) {
  last_graph_ = state_graph_->build_batch(windows);
  return encode(last_graph_, grad);
}

std::pair<NodeContext, NodeContext> Gin::batch_contexts(const replay::SampledBatch& batch,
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
  const NodeContext both = encode(graph, true);
  stats.encode_ms += ms_since(t1);
  const int64_t b = static_cast<int64_t>(batch.size());
  auto split = [&](int64_t from) {
    return NodeContext{both.features.narrow(0, from, b), both.positions.narrow(0, from, b),
                       both.mask.narrow(0, from, b)};
  };
  return {split(0), split(b)};
}

Gin::PredictionResult Gin::prediction(const replay::SampledBatch& batch, bool training) {
  PredictionResult result;
  const int history = options_.features.history;
  const int horizon = options_.features.horizon;
  // Only samples whose reference frame (t - T) belongs to the episode carry a target.
  const auto windows = prediction_targets(batch, history, horizon);
  if (windows.empty()) return result;
  const auto g = prediction_graph_->build_batch(windows, /*with_future=*/true);
  // The forward pass, Eq. 7 loss and masked ADE are shared with offline pretraining
  // (algos/predictor_training.h).
  const auto out = predictor_forward(encoder, decoder, g, horizon, training,
                                     options_.algo.teacher_forcing, prediction_generator_);
  result.loss = out.loss;
  result.ade = masked_ade(out.positions.detach(), g.future, g.future_mask);
  return result;
}

std::pair<double, double> Gin::evaluate_prediction(const replay::SampledBatch& batch) {
  GIN_CHECK(predicts_, "evaluate_prediction: this agent has no trained predictor");
  torch::NoGradGuard no_grad;
  const auto r = prediction(batch, false);
  if (!r.loss.defined()) return {0.0, 0.0};
  return {r.loss.item<double>(), r.ade};
}

void Gin::pre_rl_update(const replay::SampledBatch& batch, UpdateStats& stats) {
  if (!predicts_ || options_.algo.freeze_encoder) return;  // frozen: a pretrained predictor
  const auto t0 = Clock::now();
  for (auto& group : prediction_optimizer_->param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options())
        .lr(options_.algo.prediction_lr * stats.lr / options_.algo.lr);
  const auto r = prediction(batch, true);
  if (r.loss.defined()) {
    prediction_optimizer_->zero_grad();
    r.loss.backward();
    auto params = encoder->parameters();
    const auto dec = decoder->parameters();
    params.insert(params.end(), dec.begin(), dec.end());
    stats.prediction_grad_norm = clip_gradients(params, options_.algo.grad_clip);
    prediction_optimizer_->step();
    stats.has_prediction = true;
    stats.prediction_loss = r.loss.item<double>();
    stats.prediction_ade = r.ade;
    if (!std::isfinite(stats.prediction_loss)) throw NumericalError("non-finite prediction loss");
  }
  stats.prediction_ms = ms_since(t0);
}

namespace {

/// Row `row` of an acting batch as the pictures read it (ActingPrediction); `predicted`
/// [B, N, T, 2] or undefined.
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

void Gin::acting_outputs(const std::vector<ActInput>& inputs, bool hazard,
                         std::vector<ActResult>& results) {
  bool record = false;
  for (const ActInput& in : inputs) record = record || in.state->records_prediction();
  torch::NoGradGuard no_grad;
  const int horizon = options_.features.horizon;
  torch::Tensor predicted;  // [B, N, T, 2] in the ego frame of each row's step
  if (predicts_ && (hazard || record)) {
    decoder->eval();
    predicted = decoder
                    ->forward(last_encoding_.hidden, last_displacement(last_graph_),
                              last_graph_.positions, horizon)
                    .positions;
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto row = static_cast<int64_t>(i);
    if (hazard && predicts_)
      results[i].hazard = predicted_hazard(*inputs[i].frame, predicted[row], last_graph_.valid[row],
                                           last_graph_.ids[row], options_.features);
    if (inputs[i].state->records_prediction())
      results[i].prediction =
          acting_prediction(last_graph_, last_encoding_.z, predicted, row, horizon);
  }
}

void Gin::save_extra(torch::serialize::OutputArchive& archive) const {
  Wcsac::save_extra(archive);
  torch::serialize::OutputArchive enc, dec;
  encoder->save(enc);
  decoder->save(dec);
  archive.write("encoder", enc);
  archive.write("decoder", dec);
  if (prediction_optimizer_) {
    torch::serialize::OutputArchive opt;
    prediction_optimizer_->save(opt);
    archive.write("prediction_optimizer", opt);
  }
  archive.write("prediction_generator", prediction_generator_.get_state());
  if (encoder->random_noise)
    archive.write("noise_generator", const_cast<modules::RandomNoiseEncoderImpl&>(*encoder->random_noise).generator().get_state());
}

void Gin::load_extra(torch::serialize::InputArchive& archive) {
  Wcsac::load_extra(archive);
  load_module_checked(archive, "encoder", *encoder);
  load_module_checked(archive, "decoder", *decoder);
  if (prediction_optimizer_) {
    torch::serialize::InputArchive opt;
    archive.read("prediction_optimizer", opt);
    prediction_optimizer_->load(opt);
  }
  torch::Tensor state;
  archive.read("prediction_generator", state);
  prediction_generator_.set_state(state);
  if (encoder->random_noise) {
    archive.read("noise_generator", state);
    encoder->random_noise->generator().set_state(state);
  }
}

}  // namespace gin::algos
