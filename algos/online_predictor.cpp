#include "algos/online_predictor.h"

#include <chrono>
#include <cmath>

#include <torch/torch.h>

#include "algos/checkpoint_io.h"
#include "algos/module_util.h"
#include "algos/predictor_training.h"
#include "algos/wcsac_math.h"
#include "gin/error.h"
#include "gin/seed.h"

namespace gin::algos {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

OnlinePredictor::OnlinePredictor(modules::ContextEncoder encoder,
                                 modules::TrajectoryDecoder decoder, const FeatureOptions& features,
                                 const AlgoOptions& algo, std::uint64_t seed)
    : encoder_(std::move(encoder)),
      decoder_(std::move(decoder)),
      features_(features),
      algo_(algo),
      graph_(features),
      generator_(at::make_generator<at::CPUGeneratorImpl>(derive_seed(seed, "prediction"))) {
  optimizer_ =
      std::make_unique<torch::optim::Adam>(concat(encoder_->parameters(), decoder_->parameters()),
                                           torch::optim::AdamOptions(algo_.prediction_lr));
}

OnlinePredictor::Loss OnlinePredictor::prediction(const replay::SampledBatch& batch,
                                                  bool training) {
  Loss result;
  const int history = features_.history;
  const int horizon = features_.horizon;
  // Only samples whose reference frame (t - T) belongs to the episode carry a target.
  const auto windows = prediction_targets(batch, history, horizon);
  if (windows.empty()) return result;
  const auto g = graph_.build_batch(windows, /*with_future=*/true);
  // The forward pass, loss and masked ADE are offline pretraining's.
  const auto out = predictor_forward(encoder_, decoder_, g, horizon, training,
                                     algo_.teacher_forcing, generator_);
  result.loss = out.loss;
  result.ade = masked_ade(out.positions.detach(), g.future, g.future_mask);
  return result;
}

void OnlinePredictor::update(const replay::SampledBatch& batch, double lr, UpdateStats& stats) {
  if (algo_.freeze_encoder) return;  // frozen: a pretrained predictor
  const auto t0 = Clock::now();
  set_learning_rate(*optimizer_, algo_.prediction_lr * lr / algo_.lr);
  const auto r = prediction(batch, true);
  if (r.loss.defined()) {
    optimizer_->zero_grad();
    r.loss.backward();
    stats.prediction_grad_norm =
        clip_gradients(concat(encoder_->parameters(), decoder_->parameters()), algo_.grad_clip);
    optimizer_->step();
    stats.has_prediction = true;
    stats.prediction_loss = r.loss.item<double>();
    stats.prediction_ade = r.ade;
    if (!std::isfinite(stats.prediction_loss)) throw NumericalError("non-finite prediction loss");
  }
  stats.prediction_ms = ms_since(t0);
}

std::pair<double, double> OnlinePredictor::evaluate(const replay::SampledBatch& batch) {
  torch::NoGradGuard no_grad;
  const auto r = prediction(batch, false);
  if (!r.loss.defined()) return {0.0, 0.0};
  return {r.loss.item<double>(), r.ade};
}

torch::Tensor OnlinePredictor::rollout(const NodeContext& context,
                                       const features::SocialGraphBatch& graph) {
  torch::NoGradGuard no_grad;
  decoder_->eval();
  return decoder_
      ->forward(context.hidden, last_displacement(graph), graph.positions, features_.horizon)
      .positions;
}

void OnlinePredictor::save(torch::serialize::OutputArchive& archive) const {
  write_optimizer(archive, "prediction_optimizer", *optimizer_);
  write_generator(archive, "prediction_generator", generator_);
}

void OnlinePredictor::load(torch::serialize::InputArchive& archive) {
  read_optimizer(archive, "prediction_optimizer", *optimizer_);
  read_generator(archive, "prediction_generator", generator_);
}

}  // namespace gin::algos
