#pragma once
/// Rule-driver demonstrations: the frames of whole episodes and how each ended, as written by
/// `gin collect` and read by the offline predictor training (`gin pretrain`, `gin predict-eval`).
///
/// The file layout (little-endian, no padding, version 1) is documented in docs/FORMATS.md.
/// Vehicles are stored as replay::PackedAgent (float32), so a frame read back equals what
/// replay::pack / unpack give.
#include <cstdint>
#include <string>
#include <vector>

#include "gin/scene.h"

namespace gin::algos {

/// One recorded episode: frames[0] is the observation after reset, frames[k] the one after
/// step k (so frames.size() = steps + 1).
struct DemonstrationEpisode {
  std::uint64_t seed = 0;      ///< the environment seed of the episode
  bool success = false;        ///< reached the goal
  bool collision = false;      ///< ended by a collision
  std::string reason;          ///< termination reason ("goal", "collision", "time_limit", ...)
  double episode_return = 0.0;
  double cost = 0.0;
  double distance = 0.0;       ///< m of route progress
  std::vector<Frame> frames;
};

/// A demonstration file in memory.
struct DemonstrationSet {
  double dt = 0.1;  ///< s between frames (env.dt of the collecting config)
  std::vector<DemonstrationEpisode> episodes;

  /// Total frames over all episodes.
  long frame_count() const;
};

/// Writes `set` to `path` (temp file, then rename). Throws gin::DataError on I/O failure.
void write_demonstrations(const std::string& path, const DemonstrationSet& set);
/// Reads a file written by write_demonstrations. Throws gin::DataError naming the path when it
/// is missing, not a demonstration file, of another version, or truncated.
DemonstrationSet read_demonstrations(const std::string& path);

}  // namespace gin::algos
