// `gin render RUN_OR_CHECKPOINT [--episode K | --seed S] [--steps a:b] --out FILE.png|.svg|.gif`:
// a deterministic episode of a trained policy drawn from above, centred on the ego (north up):
// lanes, the global route, the ego (red), other vehicles (grey), hazard boxes with their speed
// margins (blue), predicted trajectories (green), vehicles for which Eq. 8 fires (orange, with
// the case), and a caption. A PNG/SVG shows one step, a GIF the steps a..b.
#include <cairo.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "envs/navigation_env.h"
#include "experiments/cli.h"
#include "experiments/commands/commands.h"
#include "experiments/commands/render_frame.h"
#include "experiments/drawing/canvas.h"
#include "experiments/drawing/episode.h"
#include "gin/error.h"

namespace gin::experiments {
namespace {

using render::draw_frame;
using render::FrameContext;

struct RenderArgs {
  std::string path;
  std::string out;
  int episode = 0;
  long long seed = -1;
  std::string steps;
  int width = 800;
  int height = 800;
  double view = 50.0;
};

/// Steps a..b (frame indices, 0 = after reset); b < 0: to the end.
struct StepRange {
  int first = 0;
  int last = -1;
  bool given = false;
};

StepRange parse_steps(const std::string& text) {
  StepRange r;
  if (text.empty()) return r;
  r.given = true;
  try {
    const auto colon = text.find(':');
    std::size_t used = 0;
    if (colon == std::string::npos) {
      r.first = r.last = std::stoi(text, &used);
      if (used != text.size()) throw std::invalid_argument(text);
    } else {
      const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
      r.first = a.empty() ? 0 : std::stoi(a, &used);
      if (!a.empty() && used != a.size()) throw std::invalid_argument(a);
      r.last = b.empty() ? -1 : std::stoi(b, &used);
      if (!b.empty() && used != b.size()) throw std::invalid_argument(b);
    }
  } catch (const std::exception&) {
    throw UsageError("--steps '" + text + "': expected N or a:b (frame numbers, 0 = after reset)");
  }
  if (r.first < 0 || (r.last >= 0 && r.last < r.first))
    throw UsageError("--steps '" + text + "': need 0 <= a <= b");
  return r;
}

void run_render(const RenderArgs& a) {
  const auto format = drawing::image_format(
      a.out, {drawing::ImageFormat::kPng, drawing::ImageFormat::kSvg, drawing::ImageFormat::kGif});
  const StepRange range = parse_steps(a.steps);
  if (format != drawing::ImageFormat::kGif && range.given && range.last != range.first)
    throw UsageError("--steps '" + a.steps + "': a " +
                     (format == drawing::ImageFormat::kSvg ? "SVG" : "PNG") +
                     " shows one step (--steps N); write a .gif for a range");
  if (a.width < 200 || a.height < 200) throw UsageError("--width/--height: at least 200 pixels");
  if (!(a.view > 5.0)) throw UsageError("--view: more than 5 m");
  drawing::LoadedPolicy policy = drawing::load_policy(a.path);
  setup_logging(policy.config.log.level);
  const std::uint64_t seed = a.seed >= 0
                                 ? static_cast<std::uint64_t>(a.seed)
                                 : drawing::evaluation_episode_seed(policy.config, a.episode);
  envs::NavigationEnv env(policy.config.env, policy.config.seed);
  const drawing::RecordedEpisode episode = drawing::record_episode(
      *policy.agent, env, policy.config, seed, range.given ? range.last : -1);
  const int frames = static_cast<int>(episode.steps.size());
  if (range.first >= frames)
    throw UsageError("--steps '" + a.steps + "': the episode ended after " +
                     std::to_string(frames - 1) + " steps (frames 0.." +
                     std::to_string(frames - 1) + ")");

  FrameContext ctx;
  ctx.episode = &episode;
  ctx.config = &policy.config;
  ctx.title =
      policy.config.method_label() + (a.seed >= 0 ? "  seed " + std::to_string(a.seed)
                                                  : "  eval episode " + std::to_string(a.episode));
  ctx.total_frames = episode.complete ? frames : -1;
  ctx.view = a.view;

  if (format == drawing::ImageFormat::kGif) {
    const int first = range.first,
              last = range.last < 0 ? frames - 1 : std::min(range.last, frames - 1);
    drawing::GifWriter gif(a.out, a.width, a.height,
                           static_cast<int>(std::lround(100.0 * policy.config.env.dt)));
    drawing::Canvas canvas(a.width, a.height);
    for (int k = first; k <= last; ++k) {
      draw_frame(canvas, ctx, episode.steps[k]);
      gif.add_frame(canvas);
    }
    gif.close();
    std::cout << "wrote " << a.out << " (" << a.width << "x" << a.height << ", " << gif.frames()
              << " frames, steps " << first << ".." << last << ")\n";
    return;
  }
  const int k = range.given ? range.first : frames - 1;
  drawing::Canvas canvas = drawing::Canvas::for_file(a.out, a.width, a.height);
  draw_frame(canvas, ctx, episode.steps[k]);
  canvas.save(a.out);
  std::cout << "wrote " << a.out << " (" << a.width << "x" << a.height << ", step " << k << " of "
            << frames - 1
            << (episode.complete ? ", episode ended: " + episode.steps.back().reason : "") << ")\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand(
      "render", "draw a deterministic episode from above: PNG/SVG of one step or an animated GIF");
  add_run_or_checkpoint_arg(*cmd, args->path);
  cmd->add_option("--out", args->out, "FILE.png or FILE.svg (one step) or FILE.gif (steps a..b)")
      ->required();
  auto* episode = cmd->add_option("--episode", args->episode,
                                  "draw the K-th evaluation episode of the run (default 0)");
  cmd->add_option("--seed", args->seed, "draw the episode with this environment seed instead")
      ->excludes(episode);
  cmd->add_option("--steps", args->steps,
                  "frames: N or a:b (0 = after reset; default: the last frame for a picture, the "
                  "whole episode for a GIF)");
  cmd->add_option("--width", args->width, "pixels (default 800)");
  cmd->add_option("--height", args->height, "pixels (default 800)");
  cmd->add_option("--view", args->view, "metres across the picture (default 50)");
  cmd->callback([args]() {
    if (args->episode < 0) throw UsageError("--episode must be >= 0");
    run_render(*args);
  });
}

}  // namespace gin::experiments
