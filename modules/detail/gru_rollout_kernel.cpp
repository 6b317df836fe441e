#include "modules/detail/gru_rollout_kernel.h"

#include <algorithm>

#include "modules/detail/gru_gates.h"
#include "modules/detail/sgemm.h"

namespace gin::modules::detail {

namespace {

bool truth_after(const GruRollout& d, int64_t t, int64_t row) {
  return d.use_truth != nullptr && d.use_truth[t * d.rows + row] > 0.5f;
}

const float* dropout_row(const GruRollout& d, int64_t t, int64_t row) {
  return d.dropout == nullptr ? nullptr : d.dropout + (t * d.rows + row) * d.hidden;
}

/// Rows of a [.., T, width] array (or of a [.., width] one) for row r0: start and row stride.
struct Rows {
  const float* p;
  int64_t ld;
};

/// A layer's state before step t.
Rows previous_state(const GruRollout& d, int64_t l, int64_t t, int64_t r0) {
  if (t == 0) return {d.initial + (l * d.rows + r0) * d.hidden, d.hidden};
  return {d.layers[l].states + (r0 * d.steps + t - 1) * d.hidden, d.steps * d.hidden};
}

/// A layer's input at step t.
Rows layer_input(const GruRollout& d, int64_t l, int64_t t, int64_t r0) {
  if (l > 0) return {d.layers[l - 1].states + (r0 * d.steps + t) * d.hidden, d.steps * d.hidden};
  const float* inputs = d.given != nullptr ? d.given : d.inputs;
  return {inputs + (r0 * d.steps + t) * d.dim, d.steps * d.dim};
}

}  // namespace

GruRolloutGradLayout gru_rollout_grad_layout(const GruRollout& r) {
  GruRolloutGradLayout g;
  const int64_t h = r.hidden, gates = 3 * h;
  auto add = [&g](int64_t size) {
    g.offset.push_back(g.total);
    g.total += size;
  };
  for (const GruRolloutLayer& layer : r.layers) {
    add(gates * layer.in);
    add(gates * h);
    add(gates);
    add(gates);
  }
  if (r.given == nullptr) {
    add(r.dim * h);
    add(r.dim);
  }
  return g;
}

int64_t gru_rollout_scratch_floats(const GruRollout& r, int64_t rows) {
  const int64_t h = r.hidden, layers = static_cast<int64_t>(r.layers.size());
  // forward: x, gx, gh, f; backward: d_next, d_disp, dh, dgx, dgh, direct, f, carries.
  return rows * (2 * r.dim + 9 * h + layers * h);
}

__attribute__((target_clones("avx512f", "arch=haswell", "default"))) void gru_rollout_forward_rows(
    const GruRollout& d, int64_t r0, int64_t rows, float* scratch) {
  const int64_t steps = d.steps, h = d.hidden, dim = d.dim, g = 3 * h;
  const int64_t layers = static_cast<int64_t>(d.layers.size());
  const bool decoder = d.given == nullptr;
  float* x = scratch;          // [rows, D] this step's input (decoder mode)
  float* gx = x + rows * dim;  // [rows, 3H]
  float* gh = gx + rows * g;   // [rows, 3H]
  float* f = gh + rows * g;    // [rows, H] features after dropout
  if (decoder) std::copy(d.first_input + r0 * dim, d.first_input + (r0 + rows) * dim, x);
  for (int64_t t = 0; t < steps; ++t) {
    if (decoder)
      for (int64_t r = 0; r < rows; ++r)
        std::copy(x + r * dim, x + (r + 1) * dim, d.inputs + ((r0 + r) * steps + t) * dim);
    for (int64_t l = 0; l < layers; ++l) {
      const GruRolloutLayer& w = d.layers[l];
      const Rows in = layer_input(d, l, t, r0), prev = previous_state(d, l, t, r0);
      sgemm(rows, g, w.in, in.p, in.ld, w.w_ih_t, g, w.b_ih, gx, g, false, false);
      sgemm(rows, g, h, prev.p, prev.ld, w.w_hh_t, g, nullptr, gh, g, false, false);
      for (int64_t r = 0; r < rows; ++r) {
        const int64_t at = (r0 + r) * steps + t;
        gru_gates_train(gx + r * g, g, gh + r * g, w.b_hh, prev.p + r * prev.ld, w.states + at * h,
                        w.gates + at * 4 * h, 1, h);
      }
    }
    if (!decoder) continue;
    const float* top = d.layers[layers - 1].states;
    for (int64_t r = 0; r < rows; ++r) {
      const int64_t at = (r0 + r) * steps + t;
      tanh_masked(top + at * h, dropout_row(d, t, r0 + r), d.features + at * h, f + r * h, h);
      // displacement = W_out f + b_out + input (the skip connection)
      float* o = d.out + at * dim;
      for (int64_t k = 0; k < dim; ++k) {
        const float* wk = d.w_out + k * h;
        const float* fr = f + r * h;
        float s = 0.0f;
        for (int64_t j = 0; j < h; ++j) s += wk[j] * fr[j];
        o[k] = s + d.b_out[k] + x[r * dim + k];
      }
      if (t + 1 < steps) {
        const float* next = truth_after(d, t, r0 + r) ? d.teacher + at * dim : o;
        std::copy(next, next + dim, x + r * dim);
      }
    }
  }
}

namespace {

/// The backward pass's scratch arrays (see gru_rollout_scratch_floats).
struct BackwardScratch {
  float* d_next;  // [rows, D] dL/d(input of step t + 1), then of step t
  float* d_disp;  // [rows, D] dL/d(displacement of step t)
  float* dh;      // [rows, H] dL/d(state of the layer being processed)
  float* dgx;     // [rows, 3H]
  float* dgh;     // [rows, 3H]
  float* direct;  // [rows, H]
  float* f;       // [rows, H]
  float* carry;   // [L, rows, H] dL/d(state after step t) from step t + 1
};

__attribute__((always_inline)) inline BackwardScratch backward_scratch(const GruRollout& d,
                                                                      int64_t rows,
                                                                      float* scratch) {
  const int64_t h = d.hidden, dim = d.dim, g = 3 * h;
  BackwardScratch s;
  s.d_next = scratch;
  s.d_disp = s.d_next + rows * dim;
  s.dh = s.d_disp + rows * dim;
  s.dgx = s.dh + rows * h;
  s.dgh = s.dgx + rows * g;
  s.direct = s.dgh + rows * g;
  s.f = s.direct + rows * h;
  s.carry = s.f + rows * h;
  return s;
}

// The steps below are inlined into each clone of gru_rollout_backward_rows, so that they are
// compiled for the clone's instruction set.

/// Before the last step: no input gradient yet, and each layer's carry is dL/d(final state).
__attribute__((always_inline)) inline void start_backward(const GruRollout& d,
                                                          const GruRolloutGrads& grad, int64_t r0,
                                                          int64_t rows, const BackwardScratch& s) {
  const int64_t h = d.hidden, dim = d.dim;
  const int64_t layers = static_cast<int64_t>(d.layers.size());
  float* const d_next = s.d_next;
  float* const carry = s.carry;
  std::fill(d_next, d_next + rows * dim, 0.0f);
  for (int64_t l = 0; l < layers; ++l) {
    float* c = carry + l * rows * h;
    if (grad.d_final != nullptr)
      std::copy(grad.d_final + (l * d.rows + r0) * h, grad.d_final + (l * d.rows + r0 + rows) * h,
                c);
    else
      std::fill(c, c + rows * h, 0.0f);
  }
}

/// Decoder mode, step t: from the displacement's gradient back through the output layer to dh,
/// the top layer's state gradient; the input's gradient starts as the displacement's.
__attribute__((always_inline)) inline void output_backward(const GruRollout& d,
                                                           const GruRolloutGrads& grad, int64_t t,
                                                           int64_t r0, int64_t rows,
                                                           float* dw_out, float* db_out,
                                                           const BackwardScratch& s) {
  const int64_t steps = d.steps, h = d.hidden, dim = d.dim;
  const int64_t layers = static_cast<int64_t>(d.layers.size());
  float* const d_next = s.d_next;
  float* const d_disp = s.d_disp;
  float* const dh = s.dh;
  float* const f = s.f;
  const float* carry_top = s.carry + (layers - 1) * rows * h;
  // The displacement's gradient: its own, plus the next input's when that input was it.
  for (int64_t r = 0; r < rows; ++r) {
    const int64_t at = (r0 + r) * steps + t;
    const bool through = t + 1 < steps && !truth_after(d, t, r0 + r);
    for (int64_t k = 0; k < dim; ++k)
      d_disp[r * dim + k] = grad.d_out[at * dim + k] + (through ? d_next[r * dim + k] : 0.0f);
    if (grad.d_teacher != nullptr)
      for (int64_t k = 0; k < dim; ++k)
        grad.d_teacher[at * dim + k] = t + 1 < steps && !through ? d_next[r * dim + k] : 0.0f;
  }
  // Output layer: dW_out += d_disp^T f, and back through the dropout and the tanh.
  for (int64_t r = 0; r < rows; ++r) {
    const int64_t at = (r0 + r) * steps + t;
    const float* y = d.features + at * h;
    const float* m = dropout_row(d, t, r0 + r);
    float* fr = f + r * h;
    for (int64_t j = 0; j < h; ++j) fr[j] = m == nullptr ? y[j] : y[j] * m[j];
    float* dr = dh + r * h;
    for (int64_t j = 0; j < h; ++j) dr[j] = 0.0f;
    for (int64_t k = 0; k < dim; ++k) {
      const float dk = d_disp[r * dim + k];
      const float* wk = d.w_out + k * h;
      float* dwk = dw_out + k * h;
      for (int64_t j = 0; j < h; ++j) {
        dwk[j] += dk * fr[j];
        dr[j] += dk * wk[j];
      }
      db_out[k] += dk;
    }
    for (int64_t j = 0; j < h; ++j) {
      const float through = (m == nullptr ? 1.0f : m[j]) * (1.0f - y[j] * y[j]);
      dr[j] = dr[j] * through + carry_top[r * h + j];
    }
  }
  // The skip connection: the input's gradient starts as the displacement's.
  std::copy(d_disp, d_disp + rows * dim, d_next);
}

/// Layer l at step t: from dh, its state's gradient, to its parameters' gradients, its carry
/// to step t - 1, and the gradient of its input (the layer below's dh, or the step's input).
__attribute__((always_inline)) inline void layer_backward(const GruRollout& d,
                                                          const GruRolloutGrads& grad,
                                                          const GruRolloutGradLayout& layout,
                                                          int64_t l, int64_t t, int64_t r0,
                                                          int64_t rows, const BackwardScratch& s) {
  const int64_t steps = d.steps, h = d.hidden, dim = d.dim, g = 3 * h;
  const bool decoder = d.given == nullptr;
  float* const d_next = s.d_next;
  float* const dh = s.dh;
  float* const dgx = s.dgx;
  float* const dgh = s.dgh;
  float* const direct = s.direct;
  float* const carry = s.carry;
  const GruRolloutLayer& w = d.layers[l];
  const Rows in = layer_input(d, l, t, r0), prev = previous_state(d, l, t, r0);
  float* carry_l = carry + l * rows * h;
  for (int64_t r = 0; r < rows; ++r) {
    const int64_t at = (r0 + r) * steps + t;
    gru_gates_backward(dh + r * h, w.gates + at * 4 * h, prev.p + r * prev.ld, dgx + r * g,
                       dgh + r * g, direct + r * h, 1, h);
  }
  float* gw_ih = grad.params + layout.offset[4 * l];
  float* gw_hh = grad.params + layout.offset[4 * l + 1];
  add_column_sums(grad.params + layout.offset[4 * l + 2], dgx, rows, g);
  add_column_sums(grad.params + layout.offset[4 * l + 3], dgh, rows, g);
  sgemm_tn(g, h, rows, dgh, g, prev.p, prev.ld, gw_hh, h, /*accumulate=*/true);
  sgemm_tn(g, w.in, rows, dgx, g, in.p, in.ld, gw_ih, w.in, /*accumulate=*/true);
  // dL/d(previous state) = the direct part + dgh W_hh: carried to step t - 1.
  sgemm_add(rows, h, g, dgh, g, w.w_hh, h, nullptr, carry_l, h, direct, h, false);
  if (l > 0) {  // the layer below's state: dgx W_ih plus what its own next step sent back
    sgemm_add(rows, h, g, dgx, g, w.w_ih, h, nullptr, dh, h, carry + (l - 1) * rows * h, h,
              false);
  } else if (decoder) {
    sgemm(rows, dim, g, dgx, g, w.w_ih, dim, nullptr, d_next, dim, /*accumulate=*/true, false);
  } else if (grad.d_given != nullptr) {
    sgemm(rows, dim, g, dgx, g, w.w_ih, dim, nullptr, grad.d_given + (r0 * steps + t) * dim,
          steps * dim, false, false);
  }
}

}  // namespace

__attribute__((target_clones("avx512f", "arch=haswell", "default"))) void gru_rollout_backward_rows(
    const GruRollout& d, const GruRolloutGrads& grad, int64_t r0, int64_t rows, float* scratch) {
  const int64_t steps = d.steps, h = d.hidden, dim = d.dim;
  const int64_t layers = static_cast<int64_t>(d.layers.size());
  const bool decoder = d.given == nullptr;
  const GruRolloutGradLayout layout = gru_rollout_grad_layout(d);
  const BackwardScratch s = backward_scratch(d, rows, scratch);
  start_backward(d, grad, r0, rows, s);
  float* dw_out = decoder ? grad.params + layout.offset[4 * layers] : nullptr;
  float* db_out = decoder ? grad.params + layout.offset[4 * layers + 1] : nullptr;
  for (int64_t t = steps - 1; t >= 0; --t) {
    if (!decoder) {
      const float* carry_top = s.carry + (layers - 1) * rows * h;
      std::copy(carry_top, carry_top + rows * h, s.dh);
    } else {
      output_backward(d, grad, t, r0, rows, dw_out, db_out, s);
    }
    for (int64_t l = layers - 1; l >= 0; --l) layer_backward(d, grad, layout, l, t, r0, rows, s);
  }
  if (decoder) std::copy(s.d_next, s.d_next + rows * dim, grad.d_first + r0 * dim);
  for (int64_t l = 0; l < layers; ++l)
    std::copy(s.carry + l * rows * h, s.carry + (l + 1) * rows * h,
              grad.d_initial + (l * d.rows + r0) * h);
}

}  // namespace gin::modules::detail
