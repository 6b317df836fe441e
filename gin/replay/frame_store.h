#pragma once
/// Compact replay: one record per environment step, windows rebuilt at sampling.
///
/// A naive transition holds s_t, s_t+1 and the 2H prediction window as float tensors (about
/// 42 KB at N 10, H 24). The store keeps instead, per step, the frame the ego sensed (ego and
/// every sensed vehicle, world coordinates, with ids, packed as float32), F_k, the action, reward,
/// cost and flags; one extra record per episode holds its final observation. At sampling it
/// unpacks the frames a batch needs and hands out windows of `const Frame*` (nullptr = no frame:
/// before the episode start, or evicted), which the batched SocialGraphBuilder turns into graphs.
///
/// Window conventions, for a transition at step t of an episode:
///   state window       frames t-H+1 .. t      (newest last; reference frame = last)
///   next-state window  frames t-H+2 .. t+1
///   prediction window  frames t-2H+1 .. t     (history ends at t-H, the reference; future after)
/// Frames from another episode, or already overwritten, are nullptr.
#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <torch/types.h>

#include "gin/features/path_tracking.h"
#include "gin/scene.h"

namespace gin::replay {

/// The path features of a step (gin/features/path_tracking.h): F_k (speed, lateral error,
/// heading error, the two errors at the look-ahead point), then the leader block.
constexpr int kPathFeatureCount = features::kPathFeatureCount;
constexpr int kActionCount = 2;
using PathFeatures = std::array<double, kPathFeatureCount>;
using Action = std::array<double, kActionCount>;

struct FrameStoreOptions {
  long capacity = 50000;      ///< records kept (about one per env step); oldest overwritten
  int history = 12;           ///< H: frames in a state window (1 for single-frame baselines)
  int prediction_window = 0;  ///< frames in the prediction window (2H for GIN, 0 = none)
  std::uint64_t seed = 1;     ///< seed of the sampling generator
};

/// One vehicle packed for storage (44 bytes).
struct PackedAgent {
  std::int32_t id = -1;
  float x = 0, y = 0, yaw = 0, vx = 0, vy = 0, ax = 0, ay = 0, yaw_rate = 0, length = 0, width = 0;
};

/// A sampled batch: tensors of the transitions and the frame windows to build graphs from.
/// `frames` owns the unpacked frames; the windows point into it (do not copy the batch).
struct SampledBatch {
  std::vector<long> records;         ///< record slot of each sample [B]
  torch::Tensor path_features;       ///< F_k at t [B, 5]
  torch::Tensor next_path_features;  ///< F_k at t+1 [B, 5]
  torch::Tensor action;              ///< [B, 2]
  torch::Tensor reward;              ///< [B]
  torch::Tensor cost;                ///< [B] (environment cost + any stored extra cost)
  torch::Tensor terminated;          ///< 1 = true terminal (no bootstrap) [B]
  torch::Tensor truncated;           ///< 1 = time limit (bootstrap through it) [B]
  std::vector<Frame> frames;         ///< unpacked frames the windows point into
  std::vector<std::vector<const Frame*>> state_windows;       ///< [B][H]
  std::vector<std::vector<const Frame*>> next_state_windows;  ///< [B][H]
  std::vector<std::vector<const Frame*>> prediction_windows;  ///< [B][P] (empty if P = 0)
  /// The first this many samples are demonstrations (set by whoever mixes the batch).
  long demonstrations = 0;
  std::size_t size() const { return records.size(); }
};

/// The samples of `a` followed by those of `b` as one batch (e.g. from two stores): the
/// tensors joined along the batch, `records` as each store numbered them, the windows pointing
/// into the joined frames.
SampledBatch concat_batches(const SampledBatch& a, const SampledBatch& b);

class FrameStore {
 public:
  explicit FrameStore(FrameStoreOptions options);

  /// Adds the transition (frame, path) --action--> (next_frame, next_path). When (frame, path)
  /// is the open tail record (the previous call's next observation, same time and ego pose) the
  /// step continues that episode; otherwise a new episode starts. A terminated or truncated step
  /// closes the episode.
  void add(const Frame& frame, const PathFeatures& path, const Action& action, double reward,
           double cost, bool terminated, bool truncated, const Frame& next_frame,
           const PathFeatures& next_path);

  /// Samples `batch_size` transitions uniformly (with replacement) with the store's generator.
  /// Throws gin::Error when the store holds no transition.
  SampledBatch sample(int batch_size);

  /// Same, for the given record slots (tests, benchmarks): every slot must hold a transition.
  SampledBatch gather(const std::vector<long>& records) const;

  /// True when record `slot` holds a transition that gather() accepts.
  bool has_transition(long slot) const {
    return slot >= 0 && slot < static_cast<long>(size_) && (ring_[slot].flags & kHasTransition);
  }
  /// Transitions that can be sampled now.
  long transitions() const { return transitions_; }
  /// Records held (transitions + final observations + an open tail).
  long records() const { return static_cast<long>(size_); }
  /// Steps added since construction (also counts overwritten ones).
  long steps_added() const { return steps_added_; }
  const FrameStoreOptions& options() const { return options_; }

  /// Bytes held per stored transition: records, their agents and heap overhead, divided by
  /// transitions (measured on the content, not an estimate).
  double bytes_per_transition() const;
  /// Bytes of the naive layout: s_t and s_t+1 windows [C, H, N] + adjacency [L+1, N, N] each,
  /// the prediction window [C, P, N] + adjacency, F_k twice, action, reward, cost, done (float32).
  static double naive_bytes_per_transition(int channels, int history, int prediction_window,
                                           int nodes, int hops);

  /// Writes the whole store (records, counters, generator state) to `path` (temp file, then
  /// rename). Throws CheckpointError on I/O failure.
  void save(const std::string& path) const;
  /// Replaces the content by a file written by save(); options must match (capacity, windows).
  void load(const std::string& path);

  /// The unpacked frame of a record slot (float32 rounding of what was added).
  Frame frame_at(long record) const;

 private:
  struct Record {
    std::int64_t seq = -1;      ///< global record number (position in the stream)
    std::int64_t episode = -1;  ///< episode counter
    double time = 0.0;
    PackedAgent ego;
    std::vector<PackedAgent> agents;
    std::array<float, kPathFeatureCount> path{};
    std::array<float, kActionCount> action{};
    float reward = 0.f;
    float cost = 0.f;
    std::uint8_t flags = 0;  ///< kHasTransition | kTerminated | kTruncated | kClosed
  };
  static constexpr std::uint8_t kHasTransition = 1, kTerminated = 2, kTruncated = 4, kClosed = 8;

  Record& push_record(const Frame& frame, const PathFeatures& path, std::int64_t episode);
  bool tail_matches(const Frame& frame) const;
  long slot_of(std::int64_t seq) const;
  /// Slot of the record `back` steps before `slot` in the same episode, or -1.
  long slot_back(long slot, long back) const;

  FrameStoreOptions options_;
  std::vector<Record> ring_;
  std::size_t size_ = 0;
  std::int64_t next_seq_ = 0;
  std::int64_t episode_ = -1;
  long transitions_ = 0;
  long steps_added_ = 0;
  std::mt19937_64 generator_;
};

/// Packs / unpacks one vehicle (float32 rounding).
PackedAgent pack(const AgentState& a);
AgentState unpack(const PackedAgent& p);

}  // namespace gin::replay
