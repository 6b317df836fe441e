#pragma once
/// Social graph feature F_d (phi_d; paper Sec. III-A: the edge weights of Eq. 5 for the graph operation of Eq. 4).
///
/// A window of frames becomes a graph of N node slots over H history frames, expressed in the
/// ego frame at a chosen reference frame of the window:
///
///  * Slot 0 is the ego. Slots 1..N-1 hold the N-1 vehicles of the reference frame nearest to
///    the ego (ties broken by id), nearest first; `Frame::agents` is, by contract, what lies
///    within the sensor range. Unfilled slots are empty: mask 0, all channels 0, no edges.
///  * A node keeps its identity across frames by `AgentState::id`. In a frame where that id is
///    absent (not yet seen, left the range, or the frame is padding) the node is masked there.
///  * History frames are window[reference - H + 1 .. reference]; indices outside the window, or
///    null pointers, are padding (mask 0). Acting: the last H frames, reference = H - 1. The
///    prediction target: a 2H window with reference H - 1 (frames H..2H-1 are the truth).
///  * Future frames (the prediction target) are window[reference + 1 .. reference + T],
///    T = FeatureOptions::horizon; missing frames or ids are masked.
///
/// Node channels (C = kNodeChannels = 10), all in the ego frame at the reference frame (origin at
/// the ego's reference position, +x along its reference heading, +y to its left):
///   0 x, 1 y            position (translated and rotated; the ego is at (0, 0) at the reference)
///   2 cos, 3 sin        of the heading difference yaw_i(t) - yaw_ego(ref) (no wrap-around jump)
///   4 vx, 5 vy          relative velocity: v_i(t) - v_ego(t), rotated into the ego frame
///                       (the ego's node: v_ego(t))
///   6 ax, 7 ay          relative acceleration: a_i(t) - a_ego(t), rotated likewise
///   8 yaw rate          relative angular velocity: w_i(t) - w_ego(t), rad/s
///   9 mask              1 where the node exists in that frame
/// The motion channels of the other vehicles are the paper's: differences, other minus ego, at
/// the same frame (the authors' features return delta v, delta a, delta w), so each vehicle's
/// own features carry its closing speed. The ego's node (slot 0) keeps its own motion: against
/// itself it would be zero, and the predictor then learns the others' motion worse
/// (docs/RESULTS.md, "GIN's online predictor and the ego's node"). All are rotated by the reference frame's ego heading, one fixed rotation
/// for the whole window. Positions stay absolute in that frame, so the decoder's displacement
/// targets are unchanged. FeatureOptions::relative_motion false: every node's own motion.
///
/// Adjacency [L+1, N, N] (L = hops), from the reference frame only:
///   a_ij = 1 when both slots are filled and d_ij <= d_close (self loops included);
///   hop_ij = the smallest k <= L with (a^k)_ij > 0 (boolean matrix powers: shortest-path hops);
///   w_ij = exp(-d_ij / edge_tau) when `wedge`, else 1, for every pair with hop_ij <= L;
///   normalisation "column": w_ij / sum_i w_ij (A D^-1, the reference's normalize_digraph);
///   "symmetric": w_ij / sqrt(D_i D_j) (D^-1/2 A D^-1/2, as the paper writes);
///   adjacency[k][i][j] = normalised w_ij where hop_ij == k, else 0.
/// Empty slots have no edges, not even a self loop (the reference joined them through hop 0).
#include <ATen/core/Tensor.h>

#include <cstdint>
#include <vector>

#include "gin/options/features.h"
#include "gin/scene.h"

namespace gin::features {

/// Channel indices of the node features.
enum NodeChannel : int {
  kChannelX = 0,
  kChannelY = 1,
  kChannelCosHeading = 2,
  kChannelSinHeading = 3,
  kChannelVx = 4,
  kChannelVy = 5,
  kChannelAx = 6,
  kChannelAy = 7,
  kChannelYawRate = 8,
  kChannelMask = 9,
  kNodeChannels = 10,
};

/// The motion channels (kChannelVx .. kChannelYawRate).
constexpr int kMotionChannels = kChannelYawRate - kChannelVx + 1;

/// Node features with each vehicle's own motion appended: nodes [B, C, H, N] in the layout
/// above with relative motion channels -> [B, C + kMotionChannels, H, N], where the new
/// channels are every node's own velocity, acceleration and yaw rate in the ego frame of the
/// reference: its relative channels plus the ego's node (slot 0, which keeps its own) of the
/// same frame; the ego's are its own; masked entries stay 0. They equal the motion channels
/// that FeatureOptions::relative_motion false builds. The decoder predicts positions in that
/// frame and needs them; the relative ones carry the closing speeds (docs/RESULTS.md, "Table II
/// with and without the relative motion channels").
at::Tensor with_own_motion(const at::Tensor& nodes);

/// Most node slots a builder accepts (FeatureOptions::nodes is validated to [2, 64]).
constexpr int kMaxGraphNodes = 64;

/// A view of consecutive frames (oldest first) and the index of the reference frame in it.
/// Null entries are padding (before the episode start or after its end). The frames are not
/// owned and must outlive the build call.
struct FrameWindow {
  const Frame* const* frames = nullptr;
  int size = 0;
  int reference = -1;  ///< index into frames; that frame must not be null

  /// A window over a vector of frame pointers; reference < 0 means the last frame.
  static FrameWindow of(const std::vector<const Frame*>& frames, int reference = -1);
};

/// One graph. Float tensors are float32, contiguous.
struct SocialGraph {
  at::Tensor nodes;        ///< [C, H, N]
  at::Tensor mask;         ///< [H, N], 1 where a node exists
  at::Tensor adjacency;    ///< [L+1, N, N]
  at::Tensor positions;    ///< [N, 2] at the reference frame, ego frame; 0 for empty slots
  at::Tensor valid;        ///< [N] mask at the reference frame (mask[H-1])
  at::Tensor ids;          ///< [N] int64 AgentState::id per slot, -1 for empty slots
  at::Tensor future;       ///< [N, T, 2] positions after the reference (defined on request)
  at::Tensor future_mask;  ///< [N, T] (defined on request)
};

/// A batch of graphs: the same tensors with a leading batch dimension B.
struct SocialGraphBatch {
  at::Tensor nodes;        ///< [B, C, H, N]
  at::Tensor mask;         ///< [B, H, N]
  at::Tensor adjacency;    ///< [B, L+1, N, N]
  at::Tensor positions;    ///< [B, N, 2]
  at::Tensor valid;        ///< [B, N]
  at::Tensor ids;          ///< [B, N] int64
  at::Tensor future;       ///< [B, N, T, 2] (defined on request)
  at::Tensor future_mask;  ///< [B, N, T] (defined on request)
};

/// Raw output buffers of one graph, row-major with the shapes of SocialGraph. A null pointer
/// means "do not write this output".
struct GraphBuffers {
  float* nodes = nullptr;        ///< C*H*N
  float* mask = nullptr;         ///< H*N
  float* adjacency = nullptr;    ///< (L+1)*N*N
  float* positions = nullptr;    ///< N*2
  float* valid = nullptr;        ///< N
  std::int64_t* ids = nullptr;   ///< N
  float* future = nullptr;       ///< N*T*2
  float* future_mask = nullptr;  ///< N*T
};

/// Builds F_d from frame windows. Immutable after construction; safe to share between threads.
class SocialGraphBuilder {
 public:
  /// Uses nodes, history, horizon, d_close, hops, wedge, edge_tau and normalization.
  explicit SocialGraphBuilder(const FeatureOptions& options);

  /// One graph; `with_future` also fills future and future_mask.
  SocialGraph build(const FrameWindow& window, bool with_future = false) const;

  /// A batch: element b is built from windows[b]. Work is on raw buffers, split across
  /// intra-op threads by batch element.
  SocialGraphBatch build_batch(const std::vector<FrameWindow>& windows,
                               bool with_future = false) const;

  /// Fills a batch allocated by allocate_batch (or tensors of the same shapes and dtypes,
  /// contiguous) in place. Writes future tensors when they are defined. Checks shapes.
  void build_batch_into(const std::vector<FrameWindow>& windows, SocialGraphBatch& out) const;

  /// Zeroed tensors of the batch shapes.
  SocialGraphBatch allocate_batch(int batch, bool with_future) const;

  /// The core: writes one graph into raw buffers (every element of each given buffer is
  /// written, so they need not be zeroed).
  void build_into(const FrameWindow& window, const GraphBuffers& out) const;

  int channels() const { return kNodeChannels; }
  int nodes() const { return options_.nodes; }
  int history() const { return options_.history; }
  int horizon() const { return options_.horizon; }
  int hops() const { return options_.hops; }
  const FeatureOptions& options() const { return options_; }

 private:
  FeatureOptions options_;
  bool symmetric_ = false;
};

}  // namespace gin::features
