#pragma once
/// The trajectory predictor (context encoder + trajectory decoder) on its own: the forward pass
/// and masked loss GIN trains online (algos/gin.cpp uses these), masked ADE/FDE with a
/// per-step error curve, the constant-velocity floor, and offline training on rule-driver
/// demonstrations (the GRIP and V-GRU baselines of the paper's Table II) with validation, early
/// stopping on ADE and a checkpoint of the best epoch.
///
/// Prediction sample: the window of frames t-H+1 .. t+T of one episode with the reference at t
/// (history ends at t, the truth is t+1 .. t+T); frames outside the episode are padding (mask 0),
/// exactly the prediction window GIN builds from its replay.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ATen/core/Generator.h>
#include <torch/types.h>

#include "algos/demonstrations.h"
#include "gin/features/social_graph.h"
#include "gin/replay/frame_store.h"
#include "gin/options/features.h"
#include "gin/options/model.h"
#include "modules/decoder.h"
#include "modules/encoders.h"

namespace gin::algos {

/// The prediction windows of a sampled batch (H + T frames each) that carry a target: those
/// whose reference frame (index history - 1) belongs to the episode. They point into `batch`.
std::vector<features::FrameWindow> prediction_targets(const replay::SampledBatch& batch,
                                                      int history, int horizon);

/// Last observed displacement per node [B, N, 2] from nodes [B, C, H, N] and mask [B, H, N]
/// (0 where either of the last two frames is missing, or when H is 1).
torch::Tensor last_displacement(const features::SocialGraphBatch& graph);

/// What one predictor pass gives.
struct PredictorForward {
  torch::Tensor loss;           ///< scalar: Eq. 6 with p = 1 (masked L1 of displacements / count)
  torch::Tensor positions;      ///< [B, N, T, 2] predicted, ego frame at the reference, m
  torch::Tensor displacements;  ///< [B, N, T, 2] predicted per-step displacements
  torch::Tensor step_mask;      ///< [B, N, T] 1 where a displacement target exists (both ends)
};

/// Runs encoder + decoder on a graph built with future targets (T = horizon). In training mode
/// the decoder gets the true displacements for teacher forcing with `teacher_forcing` ratio and
/// draws from `generator`; the modules are put back in eval mode afterwards. The loss is the
/// masked L1 of displacements divided by the number of valid entries (masked entries add
/// neither to the sum nor to the count).
PredictorForward predictor_forward(modules::ContextEncoder& encoder,
                                   modules::TrajectoryDecoder& decoder,
                                   const features::SocialGraphBatch& graph, int64_t horizon,
                                   bool training, double teacher_forcing, at::Generator& generator);

/// Masked displacement errors, accumulated over batches. Euclidean error per (sample, node,
/// step) in metres; only entries with mask 1 count (a masked entry adds neither error nor
/// count, so it cannot dilute the mean).
///   ADE = sum of valid errors / number of valid entries (over nodes and horizon steps);
///   FDE = mean error at the last horizon step T over the nodes whose frame T is real;
///   curve[k] = mean error at step k + 1 over its valid entries.
struct PredictionErrors {
  std::vector<double> step_sum;    ///< [T]
  std::vector<double> step_count;  ///< [T]

  /// Adds predicted [B, N, T, 2] vs truth [B, N, T, 2] under mask [B, N, T].
  void add(const torch::Tensor& predicted, const torch::Tensor& truth, const torch::Tensor& mask);
  /// Adds another accumulator of the same horizon.
  void merge(const PredictionErrors& other);
  double count() const;               ///< valid entries
  double ade() const;                 ///< 0 when nothing is valid
  double fde() const;                 ///< 0 when no final step is valid
  std::vector<double> curve() const;  ///< [T], 0 where a step has no valid entry
};

/// Masked ADE of one batch (PredictionErrors.ade of it), the number GIN logs as prediction_ade.
double masked_ade(const torch::Tensor& predicted, const torch::Tensor& truth,
                  const torch::Tensor& mask);

/// Constant-velocity floor: positions [B, N, T, 2] = p + v * dt * k (k = 1..T) from the
/// reference frame's position and each node's velocity over the last history step, v = (x, y at
/// the reference minus x, y one frame before) / dt in the ego frame (the motion channels are
/// relative to the ego, so they do not give a vehicle's own velocity). A node not present in
/// both frames (or H = 1) stands. `dt` in s.
torch::Tensor constant_velocity_prediction(const features::SocialGraphBatch& graph, int64_t horizon,
                                           double dt);

/// Encoder + decoder, built from the model and features sections.
struct Predictor {
  Predictor(const ModelOptions& model, const FeatureOptions& features, std::uint64_t seed);
  /// Wraps existing modules (e.g. a GIN agent's online-trained encoder and decoder).
  Predictor(modules::ContextEncoder encoder, modules::TrajectoryDecoder decoder);

  /// One file holding both modules ("encoder", "decoder" archives) and the encoder kind.
  /// Written through a temp file and a rename. Throws CheckpointError.
  void save(const std::string& path) const;
  /// Reads a file written by save(); the encoder kind and sizes must match. Throws
  /// CheckpointError naming the path.
  void load(const std::string& path);

  modules::ContextEncoder encoder{nullptr};
  modules::TrajectoryDecoder decoder{nullptr};
};

/// Loads a predictor file (Predictor::save) into existing modules, e.g. to start a GIN run
/// from a pretrained encoder (model.pretrained_encoder). Throws CheckpointError.
void load_predictor_file(const std::string& path, modules::ContextEncoder& encoder,
                         modules::TrajectoryDecoder& decoder);

/// One prediction sample: episode index and reference frame index in it.
struct PredictionSample {
  int episode = 0;
  int reference = 0;
};

/// The prediction samples of a demonstration set and their frame windows.
class PredictionDataset {
 public:
  /// Takes every `stride`-th reference frame t = 0, stride, .. of each selected episode that
  /// has at least one future frame. `episodes` lists the episode indices to use (empty = all).
  PredictionDataset(std::shared_ptr<const DemonstrationSet> set, const FeatureOptions& features,
                    std::vector<int> episodes = {}, int stride = 1);

  std::size_t size() const { return samples_.size(); }
  const std::vector<PredictionSample>& samples() const { return samples_; }
  const DemonstrationSet& set() const { return *set_; }
  /// The graphs (with future targets) of samples[indices[i]].
  features::SocialGraphBatch batch(const std::vector<std::size_t>& indices) const;
  const features::SocialGraphBuilder& builder() const { return builder_; }

 private:
  std::shared_ptr<const DemonstrationSet> set_;
  features::SocialGraphBuilder builder_;
  std::vector<PredictionSample> samples_;
};

/// Indices of the episodes to train on: successful ones only when `successes_only`.
std::vector<int> select_episodes(const DemonstrationSet& set, bool successes_only);

/// Model and constant-velocity errors of a predictor on a dataset.
struct PredictionEvaluation {
  PredictionErrors model;
  PredictionErrors constant_velocity;
  long samples = 0;
};

/// Evaluates in eval mode (no dropout, no teacher forcing), `batch_size` samples at a time.
PredictionEvaluation evaluate_predictor(Predictor& predictor, const PredictionDataset& data,
                                        int batch_size);

struct PredictorTrainingOptions {
  int epochs = 30;   ///< most epochs
  int patience = 5;  ///< stop after this many epochs without a better val ADE
  int batch_size = 64;
  long max_batches_per_epoch = 0;  ///< 0 = the whole training set each epoch
  double lr = 1e-3;
  double teacher_forcing = 0.5;
  double grad_clip = 1.0;       ///< 0 = off
  std::uint64_t seed = 1;       ///< shuffling and decoder draws
  std::string best_checkpoint;  ///< file the best epoch is saved to (empty = none)
  std::string last_checkpoint;  ///< file the last epoch is saved to (empty = none)
};

struct EpochRecord {
  int epoch = 0;            ///< 1-based
  double train_loss = 0.0;  ///< mean prediction loss of the epoch's batches
  double val_ade = 0.0;     ///< m
  double val_fde = 0.0;     ///< m
  double seconds = 0.0;     ///< wall time of the epoch (training + validation)
  bool best = false;        ///< the best validation ADE so far (checkpointed)
};

struct PredictorTrainingResult {
  std::vector<EpochRecord> epochs;
  int best_epoch = 0;
  double best_val_ade = 0.0;
  bool early_stopped = false;
};

/// Trains encoder + decoder by the masked L1 loss with Adam; after each epoch evaluates ADE on
/// `validation`, checkpoints the best epoch, stops after `patience` epochs without improvement;
/// at the end the predictor holds the best epoch's parameters. `on_epoch` (may be empty) sees
/// every epoch.
PredictorTrainingResult train_predictor(
    Predictor& predictor, const PredictionDataset& training, const PredictionDataset& validation,
    const PredictorTrainingOptions& options,
    const std::function<void(const EpochRecord&)>& on_epoch = {});

}  // namespace gin::algos
