#pragma once
/// The training decoder's rollout on raw float rows (no torch headers): every GRU layer, the
/// tanh, dropout, output layer, skip connection and teacher-forcing choice of all T steps for a
/// block of rows, forward and backward through time (decoder_train.h wraps it as one autograd
/// node). Rows of the decoder are independent (one agent each), so a block runs all its steps
/// with its states in cache. Requires sgemm_available().
#include <cstdint>
#include <vector>

namespace gin::modules::detail {

/// One GRU layer: torch's weights (gate order r, z, n) and their transposes, and the layer's tape.
struct DecoderLayer {
  int64_t in = 0;                 ///< input width (the displacement's for layer 0, else H)
  const float* w_ih = nullptr;    ///< [3H, in]
  const float* w_ih_t = nullptr;  ///< [in, 3H]
  const float* w_hh = nullptr;    ///< [3H, H]
  const float* w_hh_t = nullptr;  ///< [H, 3H]
  const float* b_ih = nullptr;    ///< [3H]
  const float* b_hh = nullptr;    ///< [3H]
  float* states = nullptr;        ///< tape [R, T, H]: the layer's state after each step
  float* gates = nullptr;         ///< tape [R, T, 4H]: r, z, n, hh_n + b_n per step
};

/// Everything a block of rows reads and writes. R rows, T steps, hidden H, displacement width D.
struct DecoderRollout {
  int64_t rows = 0, steps = 0, hidden = 0, dim = 0;
  std::vector<DecoderLayer> layers;
  const float* w_out = nullptr;        ///< output layer [D, H]
  const float* b_out = nullptr;        ///< [D]
  const float* initial = nullptr;      ///< initial states [L, R, H]
  const float* first_input = nullptr;  ///< input of step 0 [R, D]
  const float* teacher = nullptr;      ///< [R, T, D], or null
  /// [T, R]: > 0.5 where the input after step t is teacher[r, t] instead of the prediction;
  /// null: always the prediction.
  const float* use_truth = nullptr;
  const float* dropout = nullptr;      ///< [T, R, H] multipliers on the features, or null
  float* inputs = nullptr;             ///< tape [R, T, D]: each step's input
  float* features = nullptr;           ///< tape [R, T, H]: tanh of the last layer's state
  float* out = nullptr;                ///< output [R, T, D]: the displacements
};

/// Offsets of each parameter's gradient in one flat buffer (the order of decoder_train.h's
/// weights: per layer w_ih, w_hh, b_ih, b_hh; then the output weight and bias).
struct DecoderGradLayout {
  std::vector<int64_t> offset;  ///< 4 per layer, then 2
  int64_t total = 0;
};
DecoderGradLayout decoder_grad_layout(const DecoderRollout& r);

/// Floats of scratch one block of `rows` rows needs (forward or backward).
int64_t decoder_scratch_floats(const DecoderRollout& r, int64_t rows);

/// Rows [r0, r0 + rows) through all steps: fills the tapes and out.
void decoder_forward_rows(const DecoderRollout& r, int64_t r0, int64_t rows, float* scratch);

/// Backward through time of rows [r0, r0 + rows) from d_out [R, T, D]: adds the parameter
/// gradients into grads (decoder_grad_layout), writes d_initial [L, R, H], d_first [R, D] and,
/// when not null, d_teacher [R, T, D] (zero where the teacher was not used) for these rows.
void decoder_backward_rows(const DecoderRollout& r, const float* d_out, int64_t r0, int64_t rows,
                           float* grads, float* d_initial, float* d_first, float* d_teacher,
                           float* scratch);

}  // namespace gin::modules::detail
