#pragma once
/// The optional predictor component of the WCSAC algorithm (algos/wcsac.h), GIN's: the context
/// encoder and the trajectory decoder trained online by the masked L1 prediction loss on the
/// H + T windows of the replay, and the decoder rollout of the acting windows whose
/// Eq. 8 hazard is the auxiliary cost. The forward pass and the loss are offline pretraining's
/// (algos/predictor_training.h, which also builds the modules: Predictor).
#include <cstdint>
#include <memory>
#include <utility>

#include <ATen/core/Generator.h>
#include <torch/optim/adam.h>
#include <torch/serialize/archive.h>
#include <torch/types.h>

#include "algos/agent.h"
#include "algos/state_encoders.h"
#include "gin/features/social_graph.h"
#include "gin/options/algo.h"
#include "gin/options/features.h"
#include "modules/decoder.h"
#include "modules/encoders.h"

namespace gin::algos {

class OnlinePredictor {
 public:
  /// Trains `encoder` + `decoder` (shared with the state encoder); draws from a generator seeded
  /// from derive_seed(seed, "prediction").
  OnlinePredictor(modules::ContextEncoder encoder, modules::TrajectoryDecoder decoder,
                  const FeatureOptions& features, const AlgoOptions& algo, std::uint64_t seed);

  /// Frames of a prediction window (H + T): the replay keeps them.
  int window() const { return features_.history + features_.horizon; }
  /// One prediction step on the batch's prediction windows with the learning rate
  /// prediction_lr * lr / algo.lr (the RL schedule); nothing with algo.freeze_encoder.
  void update(const replay::SampledBatch& batch, double lr, UpdateStats& stats);
  /// Prediction loss and ADE of the batch, without a gradient step ({0, 0} without targets).
  std::pair<double, double> evaluate(const replay::SampledBatch& batch);
  /// The decoder's positions [B, N, T, 2] from the encoding `context` of the state graph `graph`
  /// (eval mode, no gradient), in each row's ego frame.
  torch::Tensor rollout(const NodeContext& context, const features::SocialGraphBatch& graph);
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

 private:
  struct Loss {
    torch::Tensor loss;  ///< scalar; undefined when the batch has no target
    double ade = 0.0;
  };
  Loss prediction(const replay::SampledBatch& batch, bool training);

  modules::ContextEncoder encoder_;
  modules::TrajectoryDecoder decoder_;
  FeatureOptions features_;
  AlgoOptions algo_;
  features::SocialGraphBuilder graph_;  ///< H + T frames with future targets
  std::unique_ptr<torch::optim::Adam> optimizer_;
  at::Generator generator_;
};

}  // namespace gin::algos
