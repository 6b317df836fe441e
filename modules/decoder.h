#pragma once
/// Trajectory decoder of GIN's motion predictor.
#include <cstdint>

#include <ATen/core/Generator.h>
#include <c10/util/Optional.h>
#include <torch/nn/cloneable.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/rnn.h>
#include <torch/nn/pimpl.h>
#include <torch/types.h>

namespace gin::modules {

struct TrajectoryDecoderOptions {
  /// GRU layers (must equal the encoder's).
  TORCH_ARG(int64_t, gru_layers) = 2;
  /// GRU hidden size (must equal the encoder's Dz).
  TORCH_ARG(int64_t, gru_hidden) = 64;
  /// Dropout on the GRU output (training mode only; drawn from the caller's generator).
  TORCH_ARG(double, dropout) = 0.5;
};

struct DecoderOutput {
  /// Predicted positions [B, N, T, 2]: cumulative sum of the displacements from the current
  /// position (same frame and units as the inputs, m).
  torch::Tensor positions;
  /// Predicted displacement per step [B, N, T, 2] (m per frame).
  torch::Tensor displacements;
};

/// GRU decoder initialised with the encoder's hidden state. Input of step 0 is the last observed
/// displacement; each step outputs displacement = input + Linear(dropout(tanh(GRU output)))
/// (the skip connection); the next input is that output, or with probability
/// teacher_forcing_ratio (one coin per sequence and step) the teacher's displacement.
class TrajectoryDecoderImpl : public torch::nn::Cloneable<TrajectoryDecoderImpl> {
 public:
  explicit TrajectoryDecoderImpl(const TrajectoryDecoderOptions& options = {});
  void reset() override;

  /// hidden [layers, B*N, Dz], last_displacement [B, N, 2], current_positions [B, N, 2],
  /// horizon T, teacher [B, N, T, 2] (undefined tensor = none), teacher_forcing_ratio in [0, 1]
  /// -> positions and displacements [B, N, T, 2]. The generator is required when random draws
  /// are needed (teacher forcing ratio in (0, 1), or dropout > 0 in training mode); gin::Error
  /// otherwise.
  DecoderOutput forward(const torch::Tensor& hidden, const torch::Tensor& last_displacement,
                        const torch::Tensor& current_positions, int64_t horizon,
                        const torch::Tensor& teacher = {}, double teacher_forcing_ratio = 0.0,
                        c10::optional<at::Generator> generator = c10::nullopt);

  TrajectoryDecoderOptions options;
  torch::nn::GRU gru{nullptr};
  torch::nn::Linear output{nullptr};
};
TORCH_MODULE(TrajectoryDecoder);

}  // namespace gin::modules
