#include "modules/decoder.h"

#include <utility>
#include <vector>

#include "gin/error.h"
#include "modules/detail/gru_inference.h"
#include "modules/detail/gru_rollout.h"
#include "modules/detail/random_mask.h"

namespace gin::modules {

TrajectoryDecoderImpl::TrajectoryDecoderImpl(const TrajectoryDecoderOptions& options_)
    : options(options_) {
  reset();
}

void TrajectoryDecoderImpl::reset() {
  GIN_CHECK(options.gru_layers() > 0 && options.gru_hidden() > 0,
            "TrajectoryDecoder: gru_layers and gru_hidden must be positive");
  GIN_CHECK(options.dropout() >= 0.0 && options.dropout() < 1.0,
            "TrajectoryDecoder: dropout must be in [0, 1), got " << options.dropout());
  constexpr int64_t kDisplacement = 2;  // (dx, dy)
  gru = register_module("gru",
                        torch::nn::GRU(torch::nn::GRUOptions(kDisplacement, options.gru_hidden())
                                           .num_layers(options.gru_layers())
                                           .batch_first(true)));
  output = register_module("output", torch::nn::Linear(options.gru_hidden(), kDisplacement));
}

namespace {

/// The argument checks of TrajectoryDecoderImpl::forward that need no generator.
void check_arguments(const TrajectoryDecoderOptions& options, const torch::Tensor& hidden,
                     const torch::Tensor& last_displacement,
                     const torch::Tensor& current_positions, int64_t horizon,
                     const torch::Tensor& teacher, double teacher_forcing_ratio) {
  GIN_CHECK(
      last_displacement.dim() == 3 && last_displacement.size(2) == 2,
      "TrajectoryDecoder: last_displacement must be [B, N, 2], got " << last_displacement.sizes());
  const int64_t b = last_displacement.size(0), n = last_displacement.size(1);
  GIN_CHECK(current_positions.sizes() == last_displacement.sizes(),
            "TrajectoryDecoder: current_positions must be [B, N, 2] like last_displacement, got "
                << current_positions.sizes());
  GIN_CHECK(hidden.dim() == 3 && hidden.size(0) == options.gru_layers() &&
                hidden.size(1) == b * n && hidden.size(2) == options.gru_hidden(),
            "TrajectoryDecoder: hidden must be [" << options.gru_layers() << ", " << b * n << ", "
                                                  << options.gru_hidden() << "], got "
                                                  << hidden.sizes());
  GIN_CHECK(horizon > 0, "TrajectoryDecoder: horizon must be positive, got " << horizon);
  GIN_CHECK(
      teacher_forcing_ratio >= 0.0 && teacher_forcing_ratio <= 1.0,
      "TrajectoryDecoder: teacher_forcing_ratio must be in [0, 1], got " << teacher_forcing_ratio);
  const bool forcing = teacher.defined() && teacher_forcing_ratio > 0.0;
  if (forcing)
    GIN_CHECK(teacher.dim() == 4 && teacher.size(0) == b && teacher.size(1) == n &&
                  teacher.size(2) >= horizon && teacher.size(3) == 2,
              "TrajectoryDecoder: teacher must be [" << b << ", " << n << ", " << horizon
                                                     << ", 2], got " << teacher.sizes());
}

/// What one forward call rolls out: B, N, the horizon and which random draws it makes.
struct Rollout {
  int64_t b, n, horizon;
  bool forcing;  ///< teacher forcing
  bool coin;     ///< one coin per sequence and step (ratio in (0, 1))
  bool drop;     ///< dropout on the features
  double keep;   ///< 1 - dropout
  double teacher_forcing_ratio;
};

/// With gradients, where the kernels serve the decoder: the whole rollout as one node
/// (detail/gru_rollout.h). The random draws come first, in the step-wise loop's order (per step:
/// dropout, then the teacher-forcing coin), so both forms make the same choices from the same
/// generator state.
DecoderOutput kernel_rollout(torch::nn::GRUImpl& gru, torch::nn::LinearImpl& output,
                             const TrajectoryDecoderOptions& options, const Rollout& r,
                             const torch::Tensor& hidden, const torch::Tensor& input,
                             const torch::Tensor& current_positions,
                             const torch::Tensor& teacher_flat,
                             c10::optional<at::Generator>& generator) {
  const int64_t b = r.b, n = r.n, horizon = r.horizon;
  const bool forcing = r.forcing, coin = r.coin, drop = r.drop;
  const double keep = r.keep, teacher_forcing_ratio = r.teacher_forcing_ratio;
  torch::Tensor dropout_masks, use_truth;
  if (drop) dropout_masks = torch::empty({horizon, b * n, options.gru_hidden()}, input.options());
  if (forcing)
    use_truth = coin ? torch::zeros({horizon, b * n}, input.options())
                     : torch::ones({horizon, b * n}, input.options());
  for (int64_t t = 0; t < horizon; ++t) {
    if (drop) detail::bernoulli_fill(dropout_masks[t], keep, 1.0 / keep, *generator);
    if (coin && t + 1 < horizon)
      detail::bernoulli_fill(use_truth[t], teacher_forcing_ratio, 1.0, *generator);
  }
  const torch::Tensor displacements =
      detail::decoder_rollout(gru, output, hidden, input.view({b * n, 2}), horizon,
                              forcing ? teacher_flat.contiguous() : torch::Tensor(), use_truth,
                              dropout_masks)
          .view({b, n, horizon, 2});
  return {displacements.cumsum(2) + current_positions.unsqueeze(2), displacements};
}

/// Step by step: the fused step (`fused`: the kernels without gradients and without dropout),
/// else torch's GRU.
DecoderOutput stepwise_rollout(torch::nn::GRUImpl& gru, torch::nn::LinearImpl& output,
                               const Rollout& r, bool fused, const torch::Tensor& hidden,
                               torch::Tensor input, const torch::Tensor& current_positions,
                               const torch::Tensor& teacher_flat,
                               c10::optional<at::Generator>& generator) {
  const int64_t b = r.b, n = r.n, horizon = r.horizon;
  const bool forcing = r.forcing, coin = r.coin, drop = r.drop;
  const double keep = r.keep, teacher_forcing_ratio = r.teacher_forcing_ratio;
  torch::Tensor state = hidden;
  std::vector<torch::Tensor> steps;
  steps.reserve(horizon);
  for (int64_t t = 0; t < horizon; ++t) {
    torch::Tensor out;
    if (fused) {
      state = detail::gru_step(gru, input.view({b * n, 2}), state);
      out = state[state.size(0) - 1].unsqueeze(1);
    } else {
      std::tie(out, state) = gru.forward(input, state);
    }
    torch::Tensor features = torch::tanh(out);
    if (drop)
      features = features * detail::bernoulli_mask(features.sizes(), keep, 1.0 / keep, *generator,
                                                   features.options());
    const torch::Tensor displacement = output.forward(features) + input;  // skip connection
    steps.push_back(displacement);
    if (t + 1 == horizon) break;
    if (!forcing) {
      input = displacement;
    } else {
      const torch::Tensor truth = teacher_flat.narrow(1, t, 1);
      if (!coin) {
        input = truth;
      } else {
        const torch::Tensor use_truth =
            detail::bernoulli_mask({b * n, 1, 1}, teacher_forcing_ratio, 1.0, *generator,
                                   displacement.options())
                .to(torch::kBool);
        input = torch::where(use_truth, truth, displacement);
      }
    }
  }
  const torch::Tensor displacements = torch::cat(steps, 1).view({b, n, horizon, 2});
  const torch::Tensor positions = displacements.cumsum(2) + current_positions.unsqueeze(2);
  return {positions, displacements};
}

}  // namespace

DecoderOutput TrajectoryDecoderImpl::forward(const torch::Tensor& hidden,
                                             const torch::Tensor& last_displacement,
                                             const torch::Tensor& current_positions,
                                             int64_t horizon, const torch::Tensor& teacher,
                                             double teacher_forcing_ratio,
                                             c10::optional<at::Generator> generator) {
  check_arguments(options, hidden, last_displacement, current_positions, horizon, teacher,
                  teacher_forcing_ratio);
  const int64_t b = last_displacement.size(0), n = last_displacement.size(1);
  const bool forcing = teacher.defined() && teacher_forcing_ratio > 0.0;
  const bool coin = forcing && teacher_forcing_ratio < 1.0;
  const bool drop = is_training() && options.dropout() > 0.0;
  GIN_CHECK(!(coin || drop) || generator.has_value(),
            "TrajectoryDecoder: a generator is required for teacher forcing ratio "
                << teacher_forcing_ratio << " and dropout " << (drop ? options.dropout() : 0.0));

  const torch::Tensor teacher_flat =
      forcing ? teacher.narrow(2, 0, horizon).reshape({b * n, horizon, 2}) : torch::Tensor();
  torch::Tensor input = last_displacement.reshape({b * n, 1, 2});
  const double keep = 1.0 - options.dropout();
  const Rollout r{b, n, horizon, forcing, coin, drop, keep, teacher_forcing_ratio};
  // The accelerated forms where the kernels serve this decoder: with gradients the whole rollout
  // as one node, without them (and without dropout) the fused step; elsewhere torch's GRU.
  const bool kernel = detail::decoder_kernel_supports(*gru, *output, input);
  const bool grad = torch::GradMode::is_enabled();
  const bool fused = kernel && !grad && !drop;
  if (kernel && grad)
    return kernel_rollout(*gru, *output, options, r, hidden, input, current_positions,
                          teacher_flat, generator);
  return stepwise_rollout(*gru, *output, r, fused, hidden, std::move(input), current_positions,
                          teacher_flat, generator);
}

}  // namespace gin::modules
