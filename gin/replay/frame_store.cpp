#include "gin/replay/frame_store.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "gin/error.h"
#include "gin/fault.h"

namespace gin::replay {
namespace {

/// 2: each record's path features are F_k and the leader block (10 values); 1 had F_k only.
constexpr char kMagic[] = "GINREPLAY2";
constexpr char kMagicV1[] = "GINREPLAY1";
/// Typical glibc malloc header + rounding of one heap block.
constexpr std::size_t kHeapBlockOverhead = 16;

template <class T>
void write_pod(std::ostream& os, const T& v) {
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void read_pod(std::istream& is, T& v) {
  is.read(reinterpret_cast<char*>(&v), sizeof(T));
}

bool same_pose(const PackedAgent& a, const PackedAgent& b) {
  return a.x == b.x && a.y == b.y && a.yaw == b.yaw && a.vx == b.vx && a.vy == b.vy;
}

}  // namespace

PackedAgent pack(const AgentState& a) {
  GIN_CHECK(a.id >= std::numeric_limits<std::int32_t>::min() &&
                a.id <= std::numeric_limits<std::int32_t>::max(),
            "agent id " << a.id << " does not fit the replay's 32-bit ids");
  PackedAgent p;
  p.id = static_cast<std::int32_t>(a.id);
  p.x = static_cast<float>(a.x);
  p.y = static_cast<float>(a.y);
  p.yaw = static_cast<float>(a.yaw);
  p.vx = static_cast<float>(a.vx);
  p.vy = static_cast<float>(a.vy);
  p.ax = static_cast<float>(a.ax);
  p.ay = static_cast<float>(a.ay);
  p.yaw_rate = static_cast<float>(a.yaw_rate);
  p.length = static_cast<float>(a.length);
  p.width = static_cast<float>(a.width);
  return p;
}

AgentState unpack(const PackedAgent& p) {
  AgentState a;
  a.id = p.id;
  a.x = p.x;
  a.y = p.y;
  a.yaw = p.yaw;
  a.vx = p.vx;
  a.vy = p.vy;
  a.ax = p.ax;
  a.ay = p.ay;
  a.yaw_rate = p.yaw_rate;
  a.length = p.length;
  a.width = p.width;
  return a;
}

FrameStore::FrameStore(FrameStoreOptions options) : options_(options), generator_(options.seed) {
  GIN_CHECK(options_.capacity >= 2,
            "replay capacity must be at least 2, got " << options_.capacity);
  GIN_CHECK(options_.history >= 1, "replay history must be at least 1, got " << options_.history);
  GIN_CHECK(options_.prediction_window >= 0,
            "replay prediction_window must be >= 0, got " << options_.prediction_window);
  ring_.reserve(static_cast<std::size_t>(std::min<long>(options_.capacity, 1 << 16)));
}

long FrameStore::slot_of(std::int64_t seq) const {
  return static_cast<long>(seq % options_.capacity);
}

long FrameStore::slot_back(long slot, long back) const {
  const Record& r = ring_[slot];
  const std::int64_t seq = r.seq - back;
  const std::int64_t oldest = next_seq_ - static_cast<std::int64_t>(size_);
  if (seq < oldest) return -1;
  const long s = slot_of(seq);
  if (ring_[s].episode != r.episode) return -1;
  return s;
}

FrameStore::Record& FrameStore::push_record(const Frame& frame, const PathFeatures& path,
                                            std::int64_t episode) {
  const long slot = slot_of(next_seq_);
  if (static_cast<long>(ring_.size()) <= slot) {
    ring_.emplace_back();
    ++size_;
  } else if (ring_[slot].flags & kHasTransition) {
    --transitions_;  // the oldest transition is overwritten
  }
  Record& r = ring_[slot];
  r.seq = next_seq_++;
  r.episode = episode;
  r.time = frame.time;
  r.ego = pack(frame.ego);
  r.agents.clear();
  r.agents.reserve(frame.agents.size());
  for (const AgentState& a : frame.agents) r.agents.push_back(pack(a));
  r.agents.shrink_to_fit();
  for (int i = 0; i < kPathFeatureCount; ++i) r.path[i] = static_cast<float>(path[i]);
  r.action = {};
  r.reward = r.cost = 0.f;
  r.flags = 0;
  return r;
}

bool FrameStore::tail_matches(const Frame& frame) const {
  if (size_ == 0) return false;
  const Record& tail = ring_[slot_of(next_seq_ - 1)];
  if (tail.flags & (kHasTransition | kClosed)) return false;
  return tail.time == frame.time && same_pose(tail.ego, pack(frame.ego)) &&
         tail.agents.size() == frame.agents.size();
}

void FrameStore::add(const Frame& frame, const PathFeatures& path, const Action& action,
                     double reward, double cost, bool terminated, bool truncated,
                     const Frame& next_frame, const PathFeatures& next_path) {
  GIN_CHECK(
      std::isfinite(reward) && std::isfinite(cost),
      "replay: reward and cost must be finite (reward " << reward << ", cost " << cost << ")");
  long slot;
  if (tail_matches(frame)) {
    slot = slot_of(next_seq_ - 1);
  } else {
    if (size_ > 0) ring_[slot_of(next_seq_ - 1)].flags |= kClosed;  // abandoned open tail
    ++episode_;
    push_record(frame, path, episode_);
    slot = slot_of(next_seq_ - 1);
  }
  {
    Record& r = ring_[slot];
    for (int i = 0; i < kActionCount; ++i) r.action[i] = static_cast<float>(action[i]);
    r.reward = static_cast<float>(reward);
    r.cost = static_cast<float>(cost);
    r.flags = kHasTransition | (terminated ? kTerminated : 0) | (truncated ? kTruncated : 0);
    ++transitions_;
  }
  Record& next = push_record(next_frame, next_path, episode_);
  if (terminated || truncated) next.flags |= kClosed;
  ++steps_added_;
}

SampledBatch FrameStore::sample(int batch_size) {
  GIN_CHECK_GT(batch_size, 0);
  GIN_CHECK(transitions_ > 0, "replay: cannot sample, the store holds no transition yet");
  std::uniform_int_distribution<long> pick(0, static_cast<long>(size_) - 1);
  std::vector<long> slots;
  slots.reserve(batch_size);
  while (static_cast<int>(slots.size()) < batch_size) {
    const long s = pick(generator_);
    if (ring_[s].flags & kHasTransition) slots.push_back(s);
  }
  return gather(slots);
}

SampledBatch FrameStore::gather(const std::vector<long>& slots) const {
  const long batch = static_cast<long>(slots.size());
  const int history = options_.history;
  const int window = options_.prediction_window;
  const long back_max = std::max(history, window) - 1;

  SampledBatch out;
  out.records = slots;
  out.path_features = torch::empty({batch, kPathFeatureCount});
  out.next_path_features = torch::empty({batch, kPathFeatureCount});
  out.action = torch::empty({batch, kActionCount});
  out.reward = torch::empty({batch});
  out.cost = torch::empty({batch});
  out.terminated = torch::empty({batch});
  out.truncated = torch::empty({batch});
  auto path = out.path_features.accessor<float, 2>();
  auto next_path = out.next_path_features.accessor<float, 2>();
  auto action = out.action.accessor<float, 2>();
  auto reward = out.reward.accessor<float, 1>();
  auto cost = out.cost.accessor<float, 1>();
  auto terminated = out.terminated.accessor<float, 1>();
  auto truncated = out.truncated.accessor<float, 1>();

  // Each sample needs the frames t-back_max .. t+1 of its episode; unpack each slot once.
  std::unordered_map<long, std::size_t> unpacked;
  std::vector<long> order;
  auto frame_index = [&](long slot) -> long {
    if (slot < 0) return -1;
    auto it = unpacked.find(slot);
    if (it != unpacked.end()) return static_cast<long>(it->second);
    unpacked.emplace(slot, order.size());
    order.push_back(slot);
    return static_cast<long>(order.size() - 1);
  };
  // rel[b][k] = frame index of step t - back_max + k, k in 0 .. back_max + 1.
  std::vector<std::vector<long>> rel(batch, std::vector<long>(back_max + 2, -1));
  for (long b = 0; b < batch; ++b) {
    const long s = slots[b];
    GIN_CHECK(s >= 0 && s < static_cast<long>(size_) && (ring_[s].flags & kHasTransition),
              "replay: slot " << s << " holds no transition");
    const Record& r = ring_[s];
    const long next_slot = slot_of(r.seq + 1);
    GIN_CHECK(r.seq + 1 < next_seq_ && ring_[next_slot].episode == r.episode,
              "replay: the next observation of slot " << s << " is missing");
    for (long k = 0; k <= back_max; ++k) rel[b][back_max - k] = frame_index(slot_back(s, k));
    rel[b][back_max + 1] = frame_index(next_slot);
    const Record& n = ring_[next_slot];
    for (int i = 0; i < kPathFeatureCount; ++i) {
      path[b][i] = r.path[i];
      next_path[b][i] = n.path[i];
    }
    for (int i = 0; i < kActionCount; ++i) action[b][i] = r.action[i];
    reward[b] = r.reward;
    cost[b] = r.cost;
    terminated[b] = (r.flags & kTerminated) ? 1.f : 0.f;
    truncated[b] = (r.flags & kTruncated) ? 1.f : 0.f;
  }
  out.frames.reserve(order.size());
  for (long slot : order) out.frames.push_back(frame_at(slot));
  auto ptr = [&](long index) -> const Frame* {
    return index < 0 ? nullptr : &out.frames[static_cast<std::size_t>(index)];
  };
  out.state_windows.assign(batch, std::vector<const Frame*>(history));
  out.next_state_windows.assign(batch, std::vector<const Frame*>(history));
  if (window > 0) out.prediction_windows.assign(batch, std::vector<const Frame*>(window));
  for (long b = 0; b < batch; ++b) {
    const auto& row = rel[b];
    for (int k = 0; k < history; ++k) {
      out.state_windows[b][k] = ptr(row[back_max - (history - 1) + k]);
      out.next_state_windows[b][k] = ptr(row[back_max - (history - 1) + k + 1]);
    }
    for (int k = 0; k < window; ++k)
      out.prediction_windows[b][k] = ptr(row[back_max - (window - 1) + k]);
  }
  return out;
}

Frame FrameStore::frame_at(long slot) const {
  GIN_CHECK(slot >= 0 && slot < static_cast<long>(size_), "replay: no record in slot " << slot);
  const Record& r = ring_[slot];
  Frame f;
  f.time = r.time;
  f.ego = unpack(r.ego);
  f.agents.reserve(r.agents.size());
  for (const PackedAgent& a : r.agents) f.agents.push_back(unpack(a));
  return f;
}

double FrameStore::bytes_per_transition() const {
  if (transitions_ == 0) return 0.0;
  double bytes = 0.0;
  for (std::size_t i = 0; i < size_; ++i) {
    bytes += sizeof(Record);
    if (ring_[i].agents.capacity() > 0)
      bytes += ring_[i].agents.capacity() * sizeof(PackedAgent) + kHeapBlockOverhead;
  }
  return bytes / static_cast<double>(transitions_);
}

double FrameStore::naive_bytes_per_transition(int channels, int history, int prediction_window,
                                              int nodes, int hops) {
  const double adjacency = static_cast<double>(hops + 1) * nodes * nodes;
  const double state = static_cast<double>(channels) * history * nodes + adjacency;
  const double prediction =
      prediction_window > 0 ? static_cast<double>(channels) * prediction_window * nodes + adjacency
                            : 0.0;
  const double scalars = 2.0 * kPathFeatureCount + kActionCount + 3.0;  // reward, cost, done
  return sizeof(float) * (2.0 * state + prediction + scalars);
}

void FrameStore::save(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw CheckpointError(tmp + ": cannot open replay file for writing");
    os.write(kMagic, sizeof(kMagic));
    write_pod(os, options_.capacity);
    write_pod(os, options_.history);
    write_pod(os, options_.prediction_window);
    const std::uint64_t size = size_;
    write_pod(os, size);
    write_pod(os, next_seq_);
    write_pod(os, episode_);
    write_pod(os, transitions_);
    write_pod(os, steps_added_);
    std::ostringstream gen;
    gen << generator_;
    const std::string g = gen.str();
    const std::uint64_t glen = g.size();
    write_pod(os, glen);
    os.write(g.data(), static_cast<std::streamsize>(g.size()));
    os.flush();
    fault::point("replay.partial");  // a kill here leaves a torn replay.bin.tmp
    for (std::int64_t seq = next_seq_ - static_cast<std::int64_t>(size_); seq < next_seq_; ++seq) {
      const Record& r = ring_[slot_of(seq)];
      write_pod(os, r.seq);
      write_pod(os, r.episode);
      write_pod(os, r.time);
      write_pod(os, r.ego);
      const std::uint32_t n = static_cast<std::uint32_t>(r.agents.size());
      write_pod(os, n);
      os.write(reinterpret_cast<const char*>(r.agents.data()),
               static_cast<std::streamsize>(n * sizeof(PackedAgent)));
      write_pod(os, r.path);
      write_pod(os, r.action);
      write_pod(os, r.reward);
      write_pod(os, r.cost);
      write_pod(os, r.flags);
    }
    if (!os) throw CheckpointError(tmp + ": writing the replay failed");
  }
  fault::point("replay.unrenamed");
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw CheckpointError(path + ": cannot move the replay file into place");
}

void FrameStore::load(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw CheckpointError(path + ": cannot open replay file");
  char magic[sizeof(kMagic)] = {};
  is.read(magic, sizeof(kMagic));
  if (is && std::string(magic) == kMagicV1)
    throw CheckpointError(path +
                          ": a replay of format 1 (path features without the leader block), "
                          "written by an older gin; start the run afresh or resume without "
                          "train.save_replay's file");
  if (!is || std::string(magic) != kMagic) throw CheckpointError(path + ": not a gin replay file");
  FrameStoreOptions file_options = options_;
  read_pod(is, file_options.capacity);
  read_pod(is, file_options.history);
  read_pod(is, file_options.prediction_window);
  if (file_options.capacity != options_.capacity || file_options.history != options_.history ||
      file_options.prediction_window != options_.prediction_window) {
    std::ostringstream m;
    m << path << ": replay was saved with capacity " << file_options.capacity << ", history "
      << file_options.history << ", prediction window " << file_options.prediction_window
      << "; this run uses " << options_.capacity << ", " << options_.history << ", "
      << options_.prediction_window;
    throw CheckpointError(m.str());
  }
  std::uint64_t size = 0, glen = 0;
  std::int64_t next_seq = 0, episode = 0;
  long transitions = 0, steps_added = 0;
  read_pod(is, size);
  read_pod(is, next_seq);
  read_pod(is, episode);
  read_pod(is, transitions);
  read_pod(is, steps_added);
  read_pod(is, glen);
  if (!is || size > static_cast<std::uint64_t>(options_.capacity) || glen > (1u << 20))
    throw CheckpointError(path + ": corrupt replay header");
  std::string g(glen, '\0');
  is.read(g.data(), static_cast<std::streamsize>(glen));
  std::mt19937_64 generator;
  std::istringstream gen(g);
  gen >> generator;
  std::vector<Record> ring(size);
  for (std::uint64_t i = 0; i < size; ++i) {
    Record r;
    read_pod(is, r.seq);
    read_pod(is, r.episode);
    read_pod(is, r.time);
    read_pod(is, r.ego);
    std::uint32_t n = 0;
    read_pod(is, n);
    if (!is || n > (1u << 20)) throw CheckpointError(path + ": corrupt replay record");
    r.agents.resize(n);
    is.read(reinterpret_cast<char*>(r.agents.data()),
            static_cast<std::streamsize>(n * sizeof(PackedAgent)));
    read_pod(is, r.path);
    read_pod(is, r.action);
    read_pod(is, r.reward);
    read_pod(is, r.cost);
    read_pod(is, r.flags);
    if (!is) throw CheckpointError(path + ": replay file is truncated");
    const long slot = static_cast<long>(r.seq % options_.capacity);
    if (slot < 0 || static_cast<std::uint64_t>(slot) >= size)
      throw CheckpointError(path + ": corrupt replay record order");
    ring[slot] = std::move(r);
  }
  ring_ = std::move(ring);
  size_ = size;
  next_seq_ = next_seq;
  episode_ = episode;
  transitions_ = transitions;
  steps_added_ = steps_added;
  generator_ = generator;
}

SampledBatch concat_batches(const SampledBatch& a, const SampledBatch& b) {
  SampledBatch out;
  out.records = a.records;
  out.records.insert(out.records.end(), b.records.begin(), b.records.end());
  auto join = [](const torch::Tensor& x, const torch::Tensor& y) { return torch::cat({x, y}); };
  out.path_features = join(a.path_features, b.path_features);
  out.next_path_features = join(a.next_path_features, b.next_path_features);
  out.action = join(a.action, b.action);
  out.reward = join(a.reward, b.reward);
  out.cost = join(a.cost, b.cost);
  out.terminated = join(a.terminated, b.terminated);
  out.truncated = join(a.truncated, b.truncated);
  // All frames first (no reallocation after), then the windows re-pointed into them.
  out.frames.reserve(a.frames.size() + b.frames.size());
  out.frames.insert(out.frames.end(), a.frames.begin(), a.frames.end());
  out.frames.insert(out.frames.end(), b.frames.begin(), b.frames.end());
  auto repoint = [&out](const SampledBatch& from, std::size_t offset,
                        const std::vector<std::vector<const Frame*>>& windows,
                        std::vector<std::vector<const Frame*>>& into) {
    for (const auto& window : windows) {
      std::vector<const Frame*> w;
      w.reserve(window.size());
      for (const Frame* f : window)
        w.push_back(f == nullptr ? nullptr
                                 : &out.frames[offset + static_cast<std::size_t>(
                                                            f - from.frames.data())]);
      into.push_back(std::move(w));
    }
  };
  using Windows = std::vector<std::vector<const Frame*>> SampledBatch::*;
  for (Windows member : {&SampledBatch::state_windows, &SampledBatch::next_state_windows,
                         &SampledBatch::prediction_windows}) {
    repoint(a, 0, a.*member, out.*member);
    repoint(b, a.frames.size(), b.*member, out.*member);
  }
  return out;
}

}  // namespace gin::replay
