#include "algos/predictor_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <random>
#include <sstream>

#include "gin/error.h"
#include "gin/seed.h"

namespace gin::algos {
namespace {

using torch::indexing::Slice;

modules::TrajectoryDecoderOptions decoder_options(const ModelOptions& model) {
  return modules::TrajectoryDecoderOptions()
      .gru_layers(model.gru_layers)
      .gru_hidden(model.gru_hidden)
      .dropout(model.decoder_dropout);
}

void save_modules(const modules::ContextEncoder& encoder, const modules::TrajectoryDecoder& decoder,
                  torch::serialize::OutputArchive& archive) {
  torch::serialize::OutputArchive enc, dec;
  encoder->save(enc);
  decoder->save(dec);
  archive.write("encoder", enc);
  archive.write("decoder", dec);
  archive.write("encoder_kind", c10::IValue(std::string(config::name_of(encoder->options.kind()))));
}

void load_modules(torch::serialize::InputArchive& archive, modules::ContextEncoder& encoder,
                  modules::TrajectoryDecoder& decoder, const std::string& source) {
  c10::IValue kind;
  const std::string built = config::name_of(encoder->options.kind());
  if (archive.try_read("encoder_kind", kind) && kind.isString() && kind.toStringRef() != built)
    throw CheckpointError(source + ": holds a '" + kind.toStringRef() +
                          "' encoder, the configuration builds '" + built + "'");
  torch::serialize::InputArchive enc, dec;
  archive.read("encoder", enc);
  archive.read("decoder", dec);
  encoder->load(enc);
  decoder->load(dec);
}

std::string snapshot(const modules::ContextEncoder& encoder,
                     const modules::TrajectoryDecoder& decoder) {
  torch::serialize::OutputArchive archive;
  save_modules(encoder, decoder, archive);
  std::ostringstream out;
  archive.save_to(out);
  return out.str();
}

void restore(const std::string& bytes, modules::ContextEncoder& encoder,
             modules::TrajectoryDecoder& decoder) {
  torch::serialize::InputArchive archive;
  std::istringstream in(bytes);
  archive.load_from(in);
  load_modules(archive, encoder, decoder, "<snapshot>");
}

double clip_norm(const std::vector<torch::Tensor>& params, double max_norm) {
  if (max_norm <= 0.0) return 0.0;
  return torch::nn::utils::clip_grad_norm_(params, max_norm);
}

}  // namespace

torch::Tensor last_displacement(const features::SocialGraphBatch& g) {
  const int64_t h = g.nodes.size(2);
  if (h < 2) return torch::zeros({g.nodes.size(0), g.nodes.size(3), 2});
  const torch::Tensor xy = g.nodes.index({Slice(), Slice(0, 2)});                // [B, 2, H, N]
  const torch::Tensor both = g.mask.select(1, h - 1) * g.mask.select(1, h - 2);  // [B, N]
  const torch::Tensor d = xy.select(2, h - 1) - xy.select(2, h - 2);             // [B, 2, N]
  return (d * both.unsqueeze(1)).permute({0, 2, 1}).contiguous();
}

std::vector<features::FrameWindow> prediction_targets(const replay::SampledBatch& batch,
                                                      int history, int horizon) {
  std::vector<features::FrameWindow> windows;
  for (const auto& w : batch.prediction_windows) {
    if (w.size() != static_cast<std::size_t>(history + horizon) || w[history - 1] == nullptr)
      continue;
    features::FrameWindow fw;
    fw.frames = w.data();
    fw.size = static_cast<int>(w.size());
    fw.reference = history - 1;
    windows.push_back(fw);
  }
  return windows;
}

PredictorForward predictor_forward(modules::ContextEncoder& encoder,
                                   modules::TrajectoryDecoder& decoder,
                                   const features::SocialGraphBatch& g, int64_t horizon,
                                   bool training, double teacher_forcing,
                                   at::Generator& generator) {
  GIN_CHECK(g.future.defined() && g.future_mask.defined(),
            "predictor_forward: the graph was built without future targets");
  GIN_CHECK_EQ(g.future.size(2), horizon);
  encoder->train(training);
  decoder->train(training);
  const auto encoded = encoder->forward(g.nodes, g.adjacency, g.mask);
  const torch::Tensor current = g.positions;  // [B, N, 2]
  const torch::Tensor previous =
      torch::cat({current.unsqueeze(2), g.future.narrow(2, 0, horizon - 1)}, 2);  // [B, N, T, 2]
  const torch::Tensor previous_mask =
      torch::cat({g.valid.unsqueeze(2), g.future_mask.narrow(2, 0, horizon - 1)}, 2);
  PredictorForward result;
  result.step_mask = g.future_mask * previous_mask;  // [B, N, T]
  const torch::Tensor truth = (g.future - previous) * result.step_mask.unsqueeze(-1);
  const auto out = decoder->forward(encoded.hidden, last_displacement(g), current, horizon,
                                    training ? truth : torch::Tensor(),
                                    training ? teacher_forcing : 0.0, generator);
  encoder->eval();
  decoder->eval();
  // Eq. 6 with p = 1: L1 of the displacements over valid steps, divided by their number.
  const torch::Tensor count = result.step_mask.sum().clamp_min(1.0);
  result.loss = ((out.displacements - truth).abs().sum(-1) * result.step_mask).sum() / count;
  result.positions = out.positions;
  result.displacements = out.displacements;
  return result;
}

void PredictionErrors::add(const torch::Tensor& predicted, const torch::Tensor& truth,
                           const torch::Tensor& mask) {
  GIN_CHECK(predicted.dim() == 4 && predicted.sizes() == truth.sizes(),
            "PredictionErrors::add: predicted and truth must both be [B, N, T, 2]");
  GIN_CHECK(mask.dim() == 3 && mask.size(0) == truth.size(0) && mask.size(1) == truth.size(1) &&
                mask.size(2) == truth.size(2),
            "PredictionErrors::add: mask must be [B, N, T]");
  torch::NoGradGuard no_grad;
  const int64_t horizon = truth.size(2);
  if (step_sum.empty()) {
    step_sum.assign(horizon, 0.0);
    step_count.assign(horizon, 0.0);
  }
  GIN_CHECK_EQ(static_cast<int64_t>(step_sum.size()), horizon);
  const torch::Tensor m = mask.to(torch::kDouble);
  // Masked entries are zeroed before the norm so that NaN/Inf there cannot leak in.
  const torch::Tensor diff = (predicted.to(torch::kDouble) - truth.to(torch::kDouble))
                                 .masked_fill(m.unsqueeze(-1) <= 0.0, 0.0);
  const torch::Tensor error = diff.norm(2, -1) * m;                               // [B, N, T]
  const torch::Tensor sums = error.sum(std::vector<int64_t>{0, 1}).contiguous();  // [T]
  const torch::Tensor counts = m.sum(std::vector<int64_t>{0, 1}).contiguous();    // [T]
  const double* s = sums.data_ptr<double>();
  const double* c = counts.data_ptr<double>();
  for (int64_t k = 0; k < horizon; ++k) {
    step_sum[k] += s[k];
    step_count[k] += c[k];
  }
}

void PredictionErrors::merge(const PredictionErrors& other) {
  if (other.step_sum.empty()) return;
  if (step_sum.empty()) {
    *this = other;
    return;
  }
  GIN_CHECK_EQ(step_sum.size(), other.step_sum.size());
  for (std::size_t k = 0; k < step_sum.size(); ++k) {
    step_sum[k] += other.step_sum[k];
    step_count[k] += other.step_count[k];
  }
}

double PredictionErrors::count() const {
  return std::accumulate(step_count.begin(), step_count.end(), 0.0);
}

double PredictionErrors::ade() const {
  const double n = count();
  return n > 0.0 ? std::accumulate(step_sum.begin(), step_sum.end(), 0.0) / n : 0.0;
}

double PredictionErrors::fde() const {
  if (step_count.empty() || step_count.back() <= 0.0) return 0.0;
  return step_sum.back() / step_count.back();
}

std::vector<double> PredictionErrors::curve() const {
  std::vector<double> c(step_sum.size(), 0.0);
  for (std::size_t k = 0; k < c.size(); ++k)
    if (step_count[k] > 0.0) c[k] = step_sum[k] / step_count[k];
  return c;
}

double masked_ade(const torch::Tensor& predicted, const torch::Tensor& truth,
                  const torch::Tensor& mask) {
  PredictionErrors e;
  e.add(predicted, truth, mask);
  return e.ade();
}

torch::Tensor constant_velocity_prediction(const features::SocialGraphBatch& g, int64_t horizon,
                                           double dt) {
  const int64_t h = g.nodes.size(2);
  const auto xy = [&](int64_t frame) {  // [B, N, 2]
    return g.nodes.index({Slice(), Slice(features::kChannelX, features::kChannelY + 1), frame})
        .permute({0, 2, 1});
  };
  const auto present = [&](int64_t frame) {  // [B, N, 1]
    return g.nodes.index({Slice(), features::kChannelMask, frame}).unsqueeze(2);
  };
  const torch::Tensor v = h < 2 ? torch::zeros_like(g.positions)
                                : (xy(h - 1) - xy(h - 2)) / dt * present(h - 1) * present(h - 2);
  const torch::Tensor steps =
      torch::arange(1, horizon + 1, torch::kFloat).mul(dt).view({1, 1, horizon, 1});
  return g.positions.unsqueeze(2) + v.unsqueeze(2) * steps;  // [B, N, T, 2]
}

Predictor::Predictor(const ModelOptions& model, const FeatureOptions& features,
                     std::uint64_t seed) {
  torch::manual_seed(derive_seed(seed, "torch-encoder"));
  encoder = modules::ContextEncoder(
      modules::context_encoder_options(model, features::kNodeChannels, features.hops,
                                       derive_seed(seed, "noise"))
          .own_motion(model.own_motion && features.relative_motion));
  decoder = modules::TrajectoryDecoder(decoder_options(model));
  encoder->eval();
  decoder->eval();
}

Predictor::Predictor(modules::ContextEncoder e, modules::TrajectoryDecoder d)
    : encoder(std::move(e)), decoder(std::move(d)) {}

void Predictor::save(const std::string& path) const {
  try {
    torch::serialize::OutputArchive archive;
    save_modules(encoder, decoder, archive);
    const std::string tmp = path + ".tmp";
    archive.save_to(tmp);
    std::filesystem::rename(tmp, path);
  } catch (const std::exception& e) {
    throw CheckpointError(path + ": cannot write the predictor (" + e.what() + ")");
  }
}

void Predictor::load(const std::string& path) { load_predictor_file(path, encoder, decoder); }

void load_predictor_file(const std::string& path, modules::ContextEncoder& encoder,
                         modules::TrajectoryDecoder& decoder) {
  if (!std::filesystem::is_regular_file(path))
    throw CheckpointError(path + ": no such predictor file (write one with gin pretrain)");
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    load_modules(archive, encoder, decoder, path);
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    throw CheckpointError(path + ": cannot load the predictor (" + e.what() + ")");
  }
  encoder->eval();
  decoder->eval();
}

PredictionDataset::PredictionDataset(std::shared_ptr<const DemonstrationSet> set,
                                     const FeatureOptions& features, std::vector<int> episodes,
                                     int stride)
    : set_(std::move(set)), builder_(features) {
  GIN_CHECK(set_ != nullptr, "PredictionDataset: no demonstration set");
  GIN_CHECK_GE(stride, 1);
  if (episodes.empty()) {
    episodes.resize(set_->episodes.size());
    std::iota(episodes.begin(), episodes.end(), 0);
  }
  for (int e : episodes) {
    GIN_CHECK(e >= 0 && e < static_cast<int>(set_->episodes.size()),
              "PredictionDataset: episode index " << e << " out of range");
    const int frames = static_cast<int>(set_->episodes[e].frames.size());
    for (int t = 0; t + 1 < frames; t += stride) samples_.push_back({e, t});
  }
}

features::SocialGraphBatch PredictionDataset::batch(const std::vector<std::size_t>& indices) const {
  const int history = builder_.history();
  const int horizon = builder_.horizon();
  const int size = history + horizon;
  std::vector<std::vector<const Frame*>> frames(indices.size());
  std::vector<features::FrameWindow> windows(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const PredictionSample& s = samples_.at(indices[i]);
    const auto& episode = set_->episodes[s.episode].frames;
    auto& w = frames[i];
    w.assign(size, nullptr);
    for (int k = 0; k < size; ++k) {
      const int t = s.reference - (history - 1) + k;
      if (t >= 0 && t < static_cast<int>(episode.size())) w[k] = &episode[t];
    }
    windows[i].frames = w.data();
    windows[i].size = size;
    windows[i].reference = history - 1;
  }
  return builder_.build_batch(windows, /*with_future=*/true);
}

std::vector<int> select_episodes(const DemonstrationSet& set, bool successes_only) {
  std::vector<int> out;
  for (int e = 0; e < static_cast<int>(set.episodes.size()); ++e)
    if (!successes_only || set.episodes[e].success) out.push_back(e);
  return out;
}

PredictionEvaluation evaluate_predictor(Predictor& predictor, const PredictionDataset& data,
                                        int batch_size) {
  GIN_CHECK_GE(batch_size, 1);
  torch::NoGradGuard no_grad;
  PredictionEvaluation result;
  at::Generator unused = at::make_generator<at::CPUGeneratorImpl>(0);
  const int64_t horizon = data.builder().horizon();
  for (std::size_t from = 0; from < data.size(); from += batch_size) {
    std::vector<std::size_t> idx(std::min<std::size_t>(batch_size, data.size() - from));
    std::iota(idx.begin(), idx.end(), from);
    const auto g = data.batch(idx);
    const auto f = predictor_forward(predictor.encoder, predictor.decoder, g, horizon,
                                     /*training=*/false, 0.0, unused);
    result.model.add(f.positions, g.future, g.future_mask);
    result.constant_velocity.add(constant_velocity_prediction(g, horizon, data.set().dt), g.future,
                                 g.future_mask);
    result.samples += static_cast<long>(idx.size());
  }
  return result;
}

PredictorTrainingResult train_predictor(Predictor& predictor, const PredictionDataset& training,
                                        const PredictionDataset& validation,
                                        const PredictorTrainingOptions& options,
                                        const std::function<void(const EpochRecord&)>& on_epoch) {
  GIN_CHECK(training.size() > 0, "train_predictor: the training set holds no sample");
  GIN_CHECK(validation.size() > 0, "train_predictor: the validation set holds no sample");
  GIN_CHECK_GE(options.epochs, 1);
  GIN_CHECK_GE(options.batch_size, 1);
  auto params = predictor.encoder->parameters();
  const auto dec = predictor.decoder->parameters();
  params.insert(params.end(), dec.begin(), dec.end());
  torch::optim::Adam optimizer(params, torch::optim::AdamOptions(options.lr));
  std::mt19937_64 shuffle(derive_seed(options.seed, "pretrain-shuffle"));
  at::Generator generator =
      at::make_generator<at::CPUGeneratorImpl>(derive_seed(options.seed, "pretrain-decoder"));
  const int64_t horizon = training.builder().horizon();

  PredictorTrainingResult result;
  std::string best_snapshot;
  int since_best = 0;
  std::vector<std::size_t> order(training.size());
  std::iota(order.begin(), order.end(), 0);
  for (int epoch = 1; epoch <= options.epochs; ++epoch) {
    const auto t0 = std::chrono::steady_clock::now();
    std::shuffle(order.begin(), order.end(), shuffle);
    double loss_sum = 0.0;
    long batches = 0;
    for (std::size_t from = 0; from < order.size(); from += options.batch_size) {
      if (options.max_batches_per_epoch > 0 && batches >= options.max_batches_per_epoch) break;
      const std::size_t to = std::min(order.size(), from + options.batch_size);
      const std::vector<std::size_t> idx(order.begin() + from, order.begin() + to);
      const auto g = training.batch(idx);
      const auto f = predictor_forward(predictor.encoder, predictor.decoder, g, horizon,
                                       /*training=*/true, options.teacher_forcing, generator);
      optimizer.zero_grad();
      f.loss.backward();
      clip_norm(params, options.grad_clip);
      optimizer.step();
      const double loss = f.loss.item<double>();
      if (!std::isfinite(loss)) throw NumericalError("non-finite prediction loss in pretraining");
      loss_sum += loss;
      ++batches;
    }
    const PredictionEvaluation val = evaluate_predictor(predictor, validation, options.batch_size);
    EpochRecord record;
    record.epoch = epoch;
    record.train_loss = batches > 0 ? loss_sum / batches : 0.0;
    record.val_ade = val.model.ade();
    record.val_fde = val.model.fde();
    record.best = result.epochs.empty() || record.val_ade < result.best_val_ade;
    if (record.best) {
      result.best_epoch = epoch;
      result.best_val_ade = record.val_ade;
      best_snapshot = snapshot(predictor.encoder, predictor.decoder);
      if (!options.best_checkpoint.empty()) predictor.save(options.best_checkpoint);
      since_best = 0;
    } else {
      ++since_best;
    }
    record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.epochs.push_back(record);
    if (on_epoch) on_epoch(record);
    if (since_best >= options.patience) {
      result.early_stopped = epoch < options.epochs;
      break;
    }
  }
  if (!options.last_checkpoint.empty()) predictor.save(options.last_checkpoint);
  restore(best_snapshot, predictor.encoder, predictor.decoder);
  predictor.encoder->eval();
  predictor.decoder->eval();
  return result;
}

}  // namespace gin::algos
