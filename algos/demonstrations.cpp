#include "algos/demonstrations.h"

#include <cstring>
#include <sstream>

#include "gin/error.h"
#include "gin/io/atomic_file.h"
#include "gin/replay/frame_store.h"

namespace gin::algos {
namespace {

constexpr char kMagic[8] = {'G', 'I', 'N', 'D', 'E', 'M', 'O', '\0'};
constexpr std::uint32_t kVersion = 1;
/// Guards against reading garbage as a huge count.
constexpr std::uint32_t kMaxAgentsPerFrame = 100000;
constexpr std::uint32_t kMaxReasonBytes = 1024;

template <class T>
void put(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

/// The names a reason may have in the file: "'', 'goal', 'collision', ...".
std::string quoted_end_reasons() {
  std::string s;
  for (const auto& entry : config::Names<EndReason>::entries)
    s += (s.empty() ? "'" : ", '") + std::string(entry.second) + "'";
  return s;
}

void put_agent(std::ostream& out, const AgentState& a) {
  const replay::PackedAgent p = replay::pack(a);
  put<std::int32_t>(out, p.id);
  for (float f : {p.x, p.y, p.yaw, p.vx, p.vy, p.ax, p.ay, p.yaw_rate, p.length, p.width})
    put<float>(out, f);
}

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  template <class T>
  T get() {
    if (offset_ + sizeof(T) > bytes_.size())
      throw DataError(path_ + ": truncated demonstration file (offset " + std::to_string(offset_) +
                      " of " + std::to_string(bytes_.size()) + " bytes)");
    T value;
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  std::string get_string(std::size_t n) {
    if (offset_ + n > bytes_.size()) throw DataError(path_ + ": truncated demonstration file");
    std::string s = bytes_.substr(offset_, n);
    offset_ += n;
    return s;
  }
  AgentState get_agent() {
    replay::PackedAgent p;
    p.id = get<std::int32_t>();
    for (float* f :
         {&p.x, &p.y, &p.yaw, &p.vx, &p.vy, &p.ax, &p.ay, &p.yaw_rate, &p.length, &p.width})
      *f = get<float>();
    return replay::unpack(p);
  }
  bool at_end() const { return offset_ == bytes_.size(); }

 private:
  const std::string& bytes_;
  const std::string& path_;
  std::size_t offset_ = 0;
};

}  // namespace

long DemonstrationSet::frame_count() const {
  long n = 0;
  for (const auto& e : episodes) n += static_cast<long>(e.frames.size());
  return n;
}

void write_demonstrations(const std::string& path, const DemonstrationSet& set) {
  try {
    io::write_file_atomic(path, [&](std::ostream& out) {
      out.write(kMagic, sizeof(kMagic));
      put<std::uint32_t>(out, kVersion);
      put<double>(out, set.dt);
      put<std::uint64_t>(out, set.episodes.size());
      for (const auto& e : set.episodes) {
        const std::string reason = config::name_of(e.reason);
        put<std::uint64_t>(out, e.seed);
        put<std::uint8_t>(out, e.success ? 1 : 0);
        put<std::uint8_t>(out, e.collision ? 1 : 0);
        put<std::uint32_t>(out, static_cast<std::uint32_t>(reason.size()));
        out.write(reason.data(), static_cast<std::streamsize>(reason.size()));
        put<double>(out, e.episode_return);
        put<double>(out, e.cost);
        put<double>(out, e.distance);
        put<std::uint32_t>(out, static_cast<std::uint32_t>(e.frames.size()));
        for (const Frame& f : e.frames) {
          put<double>(out, f.time);
          put_agent(out, f.ego);
          put<std::uint32_t>(out, static_cast<std::uint32_t>(f.agents.size()));
          for (const AgentState& a : f.agents) put_agent(out, a);
        }
      }
    });
  } catch (const DataError&) {
    throw;
  } catch (const Error& e) {
    throw DataError(std::string("writing demonstrations: ") + e.what());
  }
}

DemonstrationSet read_demonstrations(const std::string& path) {
  std::string bytes;
  try {
    bytes = io::read_file(path);
  } catch (const Error& e) {
    throw DataError(path + ": cannot read the demonstration file (" + e.what() + ")");
  }
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw DataError(path +
                    ": not a gin demonstration file (bad magic; write one with gin collect)");
  Reader in(bytes, path);
  in.get_string(sizeof(kMagic));
  const auto version = in.get<std::uint32_t>();
  if (version != kVersion)
    throw DataError(path + ": demonstration file version " + std::to_string(version) +
                    ", this build reads version " + std::to_string(kVersion));
  DemonstrationSet set;
  set.dt = in.get<double>();
  const auto episodes = in.get<std::uint64_t>();
  if (episodes > bytes.size()) throw DataError(path + ": corrupt episode count");
  set.episodes.resize(episodes);
  for (std::size_t k = 0; k < set.episodes.size(); ++k) {
    DemonstrationEpisode& e = set.episodes[k];
    e.seed = in.get<std::uint64_t>();
    e.success = in.get<std::uint8_t>() != 0;
    e.collision = in.get<std::uint8_t>() != 0;
    const auto reason_bytes = in.get<std::uint32_t>();
    if (reason_bytes > kMaxReasonBytes) throw DataError(path + ": corrupt reason length");
    const std::string reason = in.get_string(reason_bytes);
    if (!config::parse_name(reason, e.reason))
      throw DataError(path + ": episode " + std::to_string(k) + ": unknown end reason '" + reason +
                      "' (one of " + quoted_end_reasons() + ")");
    e.episode_return = in.get<double>();
    e.cost = in.get<double>();
    e.distance = in.get<double>();
    const auto frames = in.get<std::uint32_t>();
    if (frames > bytes.size()) throw DataError(path + ": corrupt frame count");
    e.frames.resize(frames);
    for (Frame& f : e.frames) {
      f.time = in.get<double>();
      f.ego = in.get_agent();
      const auto agents = in.get<std::uint32_t>();
      if (agents > kMaxAgentsPerFrame) throw DataError(path + ": corrupt agent count");
      f.agents.resize(agents);
      for (AgentState& a : f.agents) a = in.get_agent();
    }
    e.steps = frames > 0 ? static_cast<int>(frames) - 1 : 0;  // the reset frame, then one per step
  }
  if (!in.at_end()) throw DataError(path + ": trailing bytes after the last episode");
  return set;
}

}  // namespace gin::algos
