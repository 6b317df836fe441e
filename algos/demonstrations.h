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

#include "gin/metrics.h"
#include "gin/scene.h"

namespace gin::algos {

/// One recorded episode: frames[0] is the observation after reset, frames[k] the one after
/// step k (so frames.size() = steps + 1).
/// One episode: its outcome (return, cost, distance, steps, success, collision, reason: the
/// EpisodeSummary) and every frame.
struct DemonstrationEpisode : EpisodeSummary {
  std::uint64_t seed = 0;  ///< the environment seed of the episode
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
