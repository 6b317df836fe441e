#pragma once
/// A GRU stack rolled out over T steps for a block of rows, on raw float rows (no torch
/// headers), forward and backward through time: the training form of both the trajectory
/// decoder and the encoders' GRU (gru_rollout.h wraps it as autograd nodes). Rows are
/// independent (one agent each), so a block runs every layer and step with its states in cache;
/// each step's input projection is computed there too, and its gradients summed there, so no
/// [R, T, 3H] buffer is ever written. Requires sgemm_available().
///
/// Two modes:
///  - given inputs (the encoders): step t reads given[:, t]; the caller keeps the final states.
///  - decoder: step 0 reads first_input, and each step's displacement
///      out_t = W_out (tanh(h_top) * dropout) + b_out + input_t   (the skip connection)
///    becomes the next input, or the teacher's step where use_truth says so.
#include <cstdint>
#include <vector>

namespace gin::modules::detail {

/// One GRU layer: torch's weights (gate order r, z, n) and their transposes, and the layer's tape.
struct GruRolloutLayer {
  int64_t in = 0;                 ///< input width (D for layer 0, else H)
  const float* w_ih = nullptr;    ///< [3H, in]
  const float* w_ih_t = nullptr;  ///< [in, 3H]
  const float* w_hh = nullptr;    ///< [3H, H]
  const float* w_hh_t = nullptr;  ///< [H, 3H]
  const float* b_ih = nullptr;    ///< [3H]
  const float* b_hh = nullptr;    ///< [3H]
  float* states = nullptr;        ///< tape [R, T, H]: the layer's state after each step
  float* gates = nullptr;         ///< tape [R, T, 4H]: r, z, n, hh_n + b_n per step
};

/// Everything a block of rows reads and writes. R rows, T steps, hidden H, input width D.
struct GruRollout {
  int64_t rows = 0, steps = 0, hidden = 0, dim = 0;
  std::vector<GruRolloutLayer> layers;
  const float* initial = nullptr;  ///< initial states [L, R, H]
  const float* given = nullptr;    ///< given-inputs mode: [R, T, D]; null: decoder mode
  // Decoder mode only:
  const float* w_out = nullptr;        ///< output layer [D, H]
  const float* b_out = nullptr;        ///< [D]
  const float* first_input = nullptr;  ///< input of step 0 [R, D]
  const float* teacher = nullptr;      ///< [R, T, D], or null
  /// [T, R]: > 0.5 where the input after step t is teacher[r, t] instead of the prediction;
  /// null: always the prediction.
  const float* use_truth = nullptr;
  const float* dropout = nullptr;  ///< [T, R, H] multipliers on the features, or null
  float* inputs = nullptr;         ///< tape [R, T, D]: each step's input
  float* features = nullptr;       ///< tape [R, T, H]: tanh of the last layer's state
  float* out = nullptr;            ///< output [R, T, D]: the displacements
};

/// Offsets of each parameter's gradient in one flat buffer: per layer w_ih, w_hh, b_ih, b_hh;
/// then (decoder mode) the output weight and bias.
struct GruRolloutGradLayout {
  std::vector<int64_t> offset;
  int64_t total = 0;
};
GruRolloutGradLayout gru_rollout_grad_layout(const GruRollout& r);

/// What the backward of a block reads and writes (row-major, full-size arrays; a block touches
/// its own rows).
struct GruRolloutGrads {
  const float* d_out = nullptr;    ///< decoder mode: dL/d(displacements) [R, T, D]
  const float* d_final = nullptr;  ///< dL/d(final states) [L, R, H], or null
  float* params = nullptr;         ///< this thread's parameter gradients, added to (layout)
  float* d_initial = nullptr;      ///< [L, R, H]
  float* d_given = nullptr;        ///< given-inputs mode: [R, T, D], or null
  float* d_first = nullptr;        ///< decoder mode: [R, D]
  float* d_teacher = nullptr;      ///< decoder mode: [R, T, D] (zero where unused), or null
};

/// Floats of scratch one block of `rows` rows needs (forward or backward).
int64_t gru_rollout_scratch_floats(const GruRollout& r, int64_t rows);

/// Rows [r0, r0 + rows) through all steps: fills the tapes (and out).
void gru_rollout_forward_rows(const GruRollout& r, int64_t r0, int64_t rows, float* scratch);

/// Backward through time of rows [r0, r0 + rows).
void gru_rollout_backward_rows(const GruRollout& r, const GruRolloutGrads& g, int64_t r0,
                               int64_t rows, float* scratch);

}  // namespace gin::modules::detail
