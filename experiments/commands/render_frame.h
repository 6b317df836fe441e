#pragma once
/// One frame of `gin render` (commands/render.cpp): the world around the ego from above (lanes,
/// route, hazard boxes, predictions, vehicles), then the hazard labels, the caption and the
/// legend in pixel space.
#include <string>

namespace gin {
struct Config;
}
namespace gin::drawing {
class Canvas;
struct RecordedEpisode;
struct RecordedStep;
}  // namespace gin::drawing

namespace gin::experiments::render {

/// What every frame of one rendered episode shares.
struct FrameContext {
  const drawing::RecordedEpisode* episode;
  const Config* config;
  std::string title;
  int total_frames = -1;  ///< known when the episode was recorded to its end
  double view = 50.0;
};

/// Draws `step` of ctx.episode onto the whole canvas.
void draw_frame(drawing::Canvas& canvas, const FrameContext& ctx,
                const drawing::RecordedStep& step);

}  // namespace gin::experiments::render
