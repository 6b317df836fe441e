#include "gin/features/social_graph.h"

#include <ATen/Parallel.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "gin/error.h"

namespace gin::features {
namespace {

/// The ego frame at the reference frame: world -> local transform.
struct EgoFrame {
  double x, y, yaw, c, s;
  explicit EgoFrame(const AgentState& ego)
      : x(ego.x), y(ego.y), yaw(ego.yaw), c(std::cos(ego.yaw)), s(std::sin(ego.yaw)) {}
  /// Rotates a world vector by -yaw.
  void rotate(double wx, double wy, double& lx, double& ly) const {
    lx = c * wx + s * wy;
    ly = -s * wx + c * wy;
  }
  void to_local(double wx, double wy, double& lx, double& ly) const {
    rotate(wx - x, wy - y, lx, ly);
  }
};

const Frame* frame_at(const FrameWindow& w, int i) {
  return (i >= 0 && i < w.size) ? w.frames[i] : nullptr;
}

/// The vehicle with `id` in a frame (the ego included), or null.
const AgentState* find_agent(const Frame& f, std::int64_t id) {
  if (f.ego.id == id) return &f.ego;
  for (const AgentState& a : f.agents)
    if (a.id == id) return &a;
  return nullptr;
}

}  // namespace

FrameWindow FrameWindow::of(const std::vector<const Frame*>& frames, int reference) {
  FrameWindow w;
  w.frames = frames.data();
  w.size = static_cast<int>(frames.size());
  w.reference = reference < 0 ? w.size - 1 : reference;
  return w;
}

SocialGraphBuilder::SocialGraphBuilder(const FeatureOptions& options) : options_(options) {
  GIN_CHECK(options.nodes >= 2 && options.nodes <= kMaxGraphNodes,
            "features.nodes must be in [2, " << kMaxGraphNodes << "], got " << options.nodes);
  symmetric_ = options.normalization == NormalizationKind::symmetric;
}

namespace {

/// The slots at the reference frame: slot 0 the ego, then the nearest vehicles first (ties by
/// id). Fills slot_id (-1 when empty) and slot_ref (null when empty) for N slots; returns the
/// number filled.
int select_slots(const Frame& ref, int N, std::int64_t* slot_id,
                 const AgentState** slot_ref) {
  for (int n = 0; n < N; ++n) {
    slot_id[n] = -1;
    slot_ref[n] = nullptr;
  }
  slot_id[0] = ref.ego.id;
  slot_ref[0] = &ref.ego;
  struct Candidate {
    double d2;
    std::int64_t id;
    const AgentState* agent;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(ref.agents.size());
  for (const AgentState& a : ref.agents) {
    if (a.id == ref.ego.id) continue;
    const double dx = a.x - ref.ego.x, dy = a.y - ref.ego.y;
    candidates.push_back({dx * dx + dy * dy, a.id, &a});
  }
  const auto nearer = [](const Candidate& a, const Candidate& b) {
    return a.d2 < b.d2 || (a.d2 == b.d2 && a.id < b.id);
  };
  std::sort(candidates.begin(), candidates.end(), nearer);
  int filled = 1;
  for (std::size_t k = 0; k < candidates.size() && filled < N; ++k) {
    // A repeated id (malformed frame) takes one slot only.
    if (k > 0 && candidates[k].id == candidates[k - 1].id) continue;
    bool seen = false;
    for (int n = 1; n < filled; ++n) seen = seen || slot_id[n] == candidates[k].id;
    if (seen) continue;
    slot_id[filled] = candidates[k].id;
    slot_ref[filled] = candidates[k].agent;
    ++filled;
  }
  return filled;
}

/// Node features and mask over the history frames.
void write_node_features(const FeatureOptions& options, const FrameWindow& window,
                         const EgoFrame& ego, const std::int64_t* slot_id, int filled,
                         const GraphBuffers& out) {
  const int N = options.nodes;
  const int H = options.history;
  const int first = window.reference - H + 1;
  for (int h = 0; h < H; ++h) {
    const Frame* f = frame_at(window, first + h);
    for (int n = 0; n < N; ++n) {
      const AgentState* a = (f != nullptr && n < filled) ? find_agent(*f, slot_id[n]) : nullptr;
      if (out.mask) out.mask[h * N + n] = a ? 1.0f : 0.0f;
      if (!out.nodes) continue;
      float* p = out.nodes + h * N + n;  // channel c at p[c * H * N]
      const std::size_t cs = static_cast<std::size_t>(H) * N;
      if (!a) {
        for (int c = 0; c < kNodeChannels; ++c) p[c * cs] = 0.0f;
        continue;
      }
      // Motion relative to the ego of the same frame (other minus ego), rotated into the ego
      // frame of the reference: a vehicle standing ahead has -v_ego, one moving with the ego 0.
      // The ego's own node keeps its own motion (relative to itself it would be all zeros).
      static const AgentState still{};  // subtracted for the ego, and with relative_motion false
      const AgentState& me = options.relative_motion && n != 0 ? f->ego : still;
      double x, y, vx, vy, ax, ay;
      ego.to_local(a->x, a->y, x, y);
      ego.rotate(a->vx - me.vx, a->vy - me.vy, vx, vy);
      ego.rotate(a->ax - me.ax, a->ay - me.ay, ax, ay);
      const double dyaw = a->yaw - ego.yaw;
      p[kChannelX * cs] = static_cast<float>(x);
      p[kChannelY * cs] = static_cast<float>(y);
      p[kChannelCosHeading * cs] = static_cast<float>(std::cos(dyaw));
      p[kChannelSinHeading * cs] = static_cast<float>(std::sin(dyaw));
      p[kChannelVx * cs] = static_cast<float>(vx);
      p[kChannelVy * cs] = static_cast<float>(vy);
      p[kChannelAx * cs] = static_cast<float>(ax);
      p[kChannelAy * cs] = static_cast<float>(ay);
      p[kChannelYawRate * cs] = static_cast<float>(a->yaw_rate - me.yaw_rate);
      p[kChannelMask * cs] = 1.0f;
    }
  }
}

/// Reference-frame outputs (positions, valid, ids); lx, ly get the slots' local positions.
void write_reference_outputs(const EgoFrame& ego, int N, const std::int64_t* slot_id,
                             const AgentState* const* slot_ref, double* lx, double* ly,
                             const GraphBuffers& out) {
  for (int n = 0; n < N; ++n) {
    lx[n] = ly[n] = 0.0;
    if (slot_ref[n]) ego.to_local(slot_ref[n]->x, slot_ref[n]->y, lx[n], ly[n]);
    if (n == 0) lx[n] = ly[n] = 0.0;  // exactly the origin
    if (out.positions) {
      out.positions[2 * n] = static_cast<float>(lx[n]);
      out.positions[2 * n + 1] = static_cast<float>(ly[n]);
    }
    if (out.valid) out.valid[n] = slot_ref[n] ? 1.0f : 0.0f;
    if (out.ids) out.ids[n] = slot_id[n];
  }
}

/// hop[i][j]: shortest number of hops <= L over the binary adjacency bit rows `adj`, or L + 1
/// when farther or unreachable.
void hop_counts(const std::uint64_t* adj, int N, int filled, int L,
                int (*hop)[kMaxGraphNodes]) {
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) hop[i][j] = L + 1;
    if (i >= filled) continue;
    std::uint64_t reach = std::uint64_t{1} << i;  // row i of a^0
    hop[i][i] = 0;
    for (int k = 1; k <= L; ++k) {
      std::uint64_t next = 0;  // row i of a^k (as a boolean matrix)
      for (int j = 0; j < filled; ++j)
        if (reach >> j & 1u) next |= adj[j];
      for (int j = 0; j < filled; ++j)
        if ((next >> j & 1u) && hop[i][j] > L) hop[i][j] = k;
      reach = next;
    }
  }
}

/// The normalised adjacency [L+1, N, N] from the slots' local positions.
void write_adjacency(const FeatureOptions& options, bool symmetric, const double* lx,
                     const double* ly, int filled, float* adjacency) {
  const int N = options.nodes;
  const int L = options.hops;
  // Distances and binary adjacency as bit rows (N <= 64).
  double dist[kMaxGraphNodes][kMaxGraphNodes];
  std::uint64_t adj[kMaxGraphNodes];
  for (int i = 0; i < N; ++i) {
    adj[i] = 0;
    for (int j = 0; j < N; ++j) {
      dist[i][j] = std::hypot(lx[i] - lx[j], ly[i] - ly[j]);
      if (i < filled && j < filled && dist[i][j] <= options.d_close)
        adj[i] |= std::uint64_t{1} << j;
    }
  }
  int hop[kMaxGraphNodes][kMaxGraphNodes];
  hop_counts(adj, N, filled, L, hop);
  double w[kMaxGraphNodes][kMaxGraphNodes];
  double col[kMaxGraphNodes], row[kMaxGraphNodes];
  for (int j = 0; j < N; ++j) col[j] = row[j] = 0.0;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      w[i][j] = hop[i][j] <= L
                    ? (options.wedge ? std::exp(-dist[i][j] / options.edge_tau) : 1.0)
                    : 0.0;
      col[j] += w[i][j];
      row[i] += w[i][j];
    }
  const std::size_t nn = static_cast<std::size_t>(N) * N;
  std::memset(adjacency, 0, sizeof(float) * nn * (L + 1));
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      if (hop[i][j] > L) continue;
      const double norm = symmetric ? std::sqrt(row[i] * row[j]) : col[j];
      adjacency[hop[i][j] * nn + i * N + j] = static_cast<float>(w[i][j] / norm);
    }
}

/// Future positions and mask after the reference frame.
void write_future(const FeatureOptions& options, const FrameWindow& window, const EgoFrame& ego,
                  const std::int64_t* slot_id, int filled, const GraphBuffers& out) {
  const int N = options.nodes;
  const int T = options.horizon;
  for (int t = 0; t < T; ++t) {
    const Frame* f = frame_at(window, window.reference + 1 + t);
    for (int n = 0; n < N; ++n) {
      const AgentState* a = (f != nullptr && n < filled) ? find_agent(*f, slot_id[n]) : nullptr;
      const std::size_t k = static_cast<std::size_t>(n) * T + t;
      if (out.future_mask) out.future_mask[k] = a ? 1.0f : 0.0f;
      if (out.future) {
        double x = 0.0, y = 0.0;
        if (a) ego.to_local(a->x, a->y, x, y);
        out.future[2 * k] = static_cast<float>(x);
        out.future[2 * k + 1] = static_cast<float>(y);
      }
    }
  }
}

}  // namespace

void SocialGraphBuilder::build_into(const FrameWindow& window, const GraphBuffers& out) const {
  const int N = options_.nodes;
  GIN_CHECK(window.size > 0 && window.frames != nullptr, "social graph: empty frame window");
  GIN_CHECK(window.reference >= 0 && window.reference < window.size,
            "social graph: reference index " << window.reference << " outside a window of "
                                             << window.size << " frames");
  const Frame* ref = window.frames[window.reference];
  GIN_CHECK(ref != nullptr,
            "social graph: the reference frame (index " << window.reference << ") is padding");
  const EgoFrame ego(ref->ego);

  std::int64_t slot_id[kMaxGraphNodes];
  const AgentState* slot_ref[kMaxGraphNodes];
  const int filled = select_slots(*ref, N, slot_id, slot_ref);
  write_node_features(options_, window, ego, slot_id, filled, out);
  double lx[kMaxGraphNodes], ly[kMaxGraphNodes];
  write_reference_outputs(ego, N, slot_id, slot_ref, lx, ly, out);
  if (out.adjacency) write_adjacency(options_, symmetric_, lx, ly, filled, out.adjacency);
  if (out.future || out.future_mask) write_future(options_, window, ego, slot_id, filled, out);
}

at::Tensor with_own_motion(const at::Tensor& nodes) {
  GIN_CHECK(nodes.dim() == 4 && nodes.size(1) >= kNodeChannels,
            "with_own_motion: nodes must be [B, " << kNodeChannels << "+, H, N], got "
                                                  << nodes.sizes());
  using at::indexing::Slice;
  const at::Tensor motion = nodes.index({Slice(), Slice(kChannelVx, kChannelYawRate + 1)});
  const at::Tensor present = nodes.index({Slice(), Slice(kChannelMask, kChannelMask + 1)});
  // The ego's motion of each frame, added to every other filled slot.
  at::Tensor ego = motion.index({Slice(), Slice(), Slice(), Slice(0, 1)}).expand_as(motion);
  at::Tensor others = at::ones({1, 1, 1, nodes.size(3)}, nodes.options());
  others.index_put_({Slice(), Slice(), Slice(), 0}, 0.0);
  return at::cat({nodes, motion + ego * others * present}, 1);
}

SocialGraph SocialGraphBuilder::build(const FrameWindow& window, bool with_future) const {
  const int64_t N = nodes(), H = history(), T = horizon(), L = hops();
  const auto f32 = at::TensorOptions().dtype(at::kFloat);
  SocialGraph g;
  g.nodes = at::empty({kNodeChannels, H, N}, f32);
  g.mask = at::empty({H, N}, f32);
  g.adjacency = at::empty({L + 1, N, N}, f32);
  g.positions = at::empty({N, 2}, f32);
  g.valid = at::empty({N}, f32);
  g.ids = at::empty({N}, at::TensorOptions().dtype(at::kLong));
  GraphBuffers b;
  b.nodes = g.nodes.data_ptr<float>();
  b.mask = g.mask.data_ptr<float>();
  b.adjacency = g.adjacency.data_ptr<float>();
  b.positions = g.positions.data_ptr<float>();
  b.valid = g.valid.data_ptr<float>();
  b.ids = g.ids.data_ptr<std::int64_t>();
  if (with_future) {
    g.future = at::empty({N, T, 2}, f32);
    g.future_mask = at::empty({N, T}, f32);
    b.future = g.future.data_ptr<float>();
    b.future_mask = g.future_mask.data_ptr<float>();
  }
  build_into(window, b);
  return g;
}

SocialGraphBatch SocialGraphBuilder::allocate_batch(int batch, bool with_future) const {
  GIN_CHECK(batch >= 0, "social graph batch size must be non-negative, got " << batch);
  const int64_t B = batch, N = nodes(), H = history(), T = horizon(), L = hops();
  const auto f32 = at::TensorOptions().dtype(at::kFloat);
  SocialGraphBatch g;
  g.nodes = at::zeros({B, kNodeChannels, H, N}, f32);
  g.mask = at::zeros({B, H, N}, f32);
  g.adjacency = at::zeros({B, L + 1, N, N}, f32);
  g.positions = at::zeros({B, N, 2}, f32);
  g.valid = at::zeros({B, N}, f32);
  g.ids = at::full({B, N}, -1, at::TensorOptions().dtype(at::kLong));
  if (with_future) {
    g.future = at::zeros({B, N, T, 2}, f32);
    g.future_mask = at::zeros({B, N, T}, f32);
  }
  return g;
}

namespace {
void check_batch_tensor(const at::Tensor& t, const char* name, at::IntArrayRef shape,
                        at::ScalarType dtype) {
  GIN_CHECK(t.defined(), "social graph batch: " << name << " is not allocated");
  GIN_CHECK(t.sizes() == shape,
            "social graph batch: " << name << " has shape " << t.sizes() << ", expected " << shape);
  GIN_CHECK(t.scalar_type() == dtype && t.is_contiguous() && t.device().is_cpu(),
            "social graph batch: " << name << " must be a contiguous CPU tensor of "
                                   << at::toString(dtype));
}
}  // namespace

void SocialGraphBuilder::build_batch_into(const std::vector<FrameWindow>& windows,
                                          SocialGraphBatch& out) const {
  const int64_t B = static_cast<int64_t>(windows.size());
  const int64_t N = nodes(), H = history(), T = horizon(), L = hops();
  check_batch_tensor(out.nodes, "nodes", {B, kNodeChannels, H, N}, at::kFloat);
  check_batch_tensor(out.mask, "mask", {B, H, N}, at::kFloat);
  check_batch_tensor(out.adjacency, "adjacency", {B, L + 1, N, N}, at::kFloat);
  check_batch_tensor(out.positions, "positions", {B, N, 2}, at::kFloat);
  check_batch_tensor(out.valid, "valid", {B, N}, at::kFloat);
  check_batch_tensor(out.ids, "ids", {B, N}, at::kLong);
  const bool future = out.future.defined();
  GIN_CHECK(future == out.future_mask.defined(),
            "social graph batch: future and future_mask must both be allocated or neither");
  if (future) {
    check_batch_tensor(out.future, "future", {B, N, T, 2}, at::kFloat);
    check_batch_tensor(out.future_mask, "future_mask", {B, N, T}, at::kFloat);
  }
  float* nodes_p = out.nodes.data_ptr<float>();
  float* mask_p = out.mask.data_ptr<float>();
  float* adj_p = out.adjacency.data_ptr<float>();
  float* pos_p = out.positions.data_ptr<float>();
  float* valid_p = out.valid.data_ptr<float>();
  std::int64_t* ids_p = out.ids.data_ptr<std::int64_t>();
  float* fut_p = future ? out.future.data_ptr<float>() : nullptr;
  float* fmask_p = future ? out.future_mask.data_ptr<float>() : nullptr;
  constexpr int64_t kGrain = 16;  // windows per task: small batches stay on the caller's thread
  at::parallel_for(0, B, kGrain, [&](int64_t begin, int64_t end) {
    for (int64_t b = begin; b < end; ++b) {
      GraphBuffers g;
      g.nodes = nodes_p + b * kNodeChannels * H * N;
      g.mask = mask_p + b * H * N;
      g.adjacency = adj_p + b * (L + 1) * N * N;
      g.positions = pos_p + b * N * 2;
      g.valid = valid_p + b * N;
      g.ids = ids_p + b * N;
      if (future) {
        g.future = fut_p + b * N * T * 2;
        g.future_mask = fmask_p + b * N * T;
      }
      build_into(windows[static_cast<std::size_t>(b)], g);
    }
  });
}

SocialGraphBatch SocialGraphBuilder::build_batch(const std::vector<FrameWindow>& windows,
                                                 bool with_future) const {
  SocialGraphBatch out = allocate_batch(static_cast<int>(windows.size()), with_future);
  build_batch_into(windows, out);
  return out;
}

}  // namespace gin::features
