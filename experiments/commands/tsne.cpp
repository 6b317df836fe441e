// `gin tsne RUN_OR_CHECKPOINT --out FILE.png [--episodes N] [--clusters K]`: see tsne.h.
#include "experiments/commands/tsne.h"

#include <cairo.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <numeric>
#include <random>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "envs/navigation_env.h"
#include "experiments/analysis/embedding.h"
#include "experiments/cli.h"
#include "experiments/commands/commands.h"
#include "experiments/drawing/canvas.h"
#include "experiments/drawing/episode.h"
#include "gin/error.h"
#include "gin/seed.h"

namespace gin::experiments {

namespace {

using drawing::Align;
using drawing::ChartArea;
using drawing::TextStyle;

struct TsneArgs {
  std::string path;
  std::string out;
  int episodes = 0;
  int clusters = 6;
  int max_points = 1500;
  double perplexity = 30.0;
  int iterations = 1000;
  bool with_ego = false;
  int width = 1500;
  int height = 820;
};

/// One other vehicle at one step: its Z and its trajectory relative to its current position
/// (ego frame axes: +x the ego's heading).
struct ContextSample {
  std::vector<float> z;
  Polyline history, future;
};

Polyline relative(const Polyline& line, Vec2 origin) {
  Polyline out;
  for (const Vec2& p : line) out.push_back({p.x - origin.x, p.y - origin.y});
  return out;
}

void stroke_line(cairo_t* cr, const ChartArea& a, const Polyline& line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, a.px(line[i].x), a.py(line[i].y));
    else
      cairo_line_to(cr, a.px(line[i].x), a.py(line[i].y));
  }
  cairo_stroke(cr);
}

void check_args(const TsneArgs& a) {
  drawing::image_format(a.out, {drawing::ImageFormat::kPng, drawing::ImageFormat::kSvg});
  if (a.clusters < 1 || a.clusters > 12) throw UsageError("--clusters: 1 to 12");
  if (a.max_points < 20) throw UsageError("--max-points: at least 20");
  if (a.width < 600 || a.height < 400)
    throw UsageError("--width/--height: at least 600x400 pixels");
}

/// The context samples of `episodes` evaluation episodes; has_future: some have a predicted
/// future.
std::vector<ContextSample> collect_samples(const TsneArgs& a, const drawing::LoadedPolicy& policy,
                                           int episodes, bool& has_future) {
  envs::NavigationEnv env(policy.config.env, policy.config.seed);
  std::vector<ContextSample> samples;
  for (int k = 0; k < episodes; ++k) {
    const auto e = drawing::record_episode(*policy.agent, env, policy.config,
                                           drawing::evaluation_episode_seed(policy.config, k), -1);
    for (const auto& step : e.steps) {
      const auto& p = step.prediction;
      for (std::size_t n = a.with_ego ? 0 : 1; n < p.ids.size(); ++n) {
        if (p.history.empty() || p.history[n].empty()) continue;
        ContextSample s;
        s.z.assign(p.z.begin() + n * p.z_dim, p.z.begin() + (n + 1) * p.z_dim);
        const Vec2 origin = p.history[n].back();
        s.history = relative(p.history[n], origin);
        s.future = relative(p.future[n], origin);
        has_future = has_future || s.future.size() > 1;
        samples.push_back(std::move(s));
      }
    }
  }
  return samples;
}

/// The samples' Z as the rows of a matrix.
Eigen::MatrixXd context_matrix(const std::vector<ContextSample>& samples) {
  const Eigen::Index n = static_cast<Eigen::Index>(samples.size());
  const int dz = static_cast<int>(samples.front().z.size());
  Eigen::MatrixXd z(n, dz);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < dz; ++c) z(i, c) = samples[i].z[c];
  return z;
}

/// The two title lines.
void draw_title(cairo_t* cr, const TsneArgs& a, const drawing::LoadedPolicy& policy,
                const TsneResult& embedded, Eigen::Index n, int episodes, int k,
                bool has_future) {
  char head[256];
  std::snprintf(head, sizeof head,
                "Social context Z of %s vehicles: %d vectors from %d evaluation episode%s, t-SNE "
                "(perplexity %.0f, KL %.2f), %d k-means clusters",
                a.with_ego ? "the ego and other" : "other", static_cast<int>(n), episodes,
                episodes == 1 ? "" : "s", embedded.perplexity, embedded.kl.back(), k);
  drawing::draw_text(cr, 20, 22, policy.config.method_label() + ": " + head,
                     TextStyle{16.0, true, drawing::hex(0x111111)});
  drawing::draw_text(
      cr, 20, 48,
      "Right: each cluster's trajectories relative to the vehicle's current position, "
      "axes along the ego's heading (x forward, y left). Blue: observed history; red: "
      "predicted future" +
          std::string(has_future ? "." : " (no predictor in this run)."),
      TextStyle{12.5, false, drawing::hex(0x444444)});
}

/// The map (left, square): the embedded points coloured by cluster, and each cluster's number
/// at its centre. Returns the map's area.
ChartArea draw_map(cairo_t* cr, const TsneArgs& a, double top, const TsneResult& embedded,
                   const KMeansResult& clusters, Eigen::Index n, int k) {
  const double map_size = std::min(a.height - top - 60, a.width * 0.45);
  ChartArea map;
  map.x = 70;
  map.y = top + 20;
  map.w = map.h = map_size;
  const Eigen::Vector2d lo = embedded.embedding.colwise().minCoeff(),
                        hi = embedded.embedding.colwise().maxCoeff();
  const double span = std::max(hi.x() - lo.x(), hi.y() - lo.y()) * 1.08 + 1e-9;
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  map.x_lo = mid.x() - span / 2;
  map.x_hi = mid.x() + span / 2;
  map.y_lo = mid.y() - span / 2;
  map.y_hi = mid.y() + span / 2;
  drawing::draw_axes(cr, map, drawing::nice_ticks(map.x_lo, map.x_hi, 5),
                     drawing::nice_ticks(map.y_lo, map.y_hi, 5), "t-SNE 1", "t-SNE 2", "");
  cairo_save(cr);
  cairo_rectangle(cr, map.x, map.y, map.w, map.h);
  cairo_clip(cr);
  for (Eigen::Index i = 0; i < n; ++i) {
    cairo_arc(cr, map.px(embedded.embedding(i, 0)), map.py(embedded.embedding(i, 1)), 3.0, 0,
              2 * M_PI);
    drawing::set_colour(cr, drawing::category_colour(clusters.labels[i]), 0.75);
    cairo_fill(cr);
  }
  cairo_restore(cr);
  for (int c = 0; c < k; ++c) {
    const double x = map.px(clusters.centres(c, 0)), y = map.py(clusters.centres(c, 1));
    cairo_new_path(cr);  // draw_text leaves a current point: no line from the last label
    cairo_arc(cr, x, y, 12, 0, 2 * M_PI);
    drawing::set_colour(cr, drawing::hex(0xffffff), 0.9);
    cairo_fill_preserve(cr);
    drawing::set_colour(cr, drawing::category_colour(c));
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
    drawing::draw_text(cr, x, y, std::to_string(c), TextStyle{13.0, true, drawing::hex(0x111111)},
                       Align::kCenter);
  }
  return map;
}

/// Trajectory panels (right of the map), one per cluster: a seeded sample of its members'
/// histories and futures, on one shared metre scale so that lengths compare across clusters.
void draw_cluster_panels(cairo_t* cr, const TsneArgs& a, double top, const ChartArea& map,
                         const std::vector<ContextSample>& samples, const KMeansResult& clusters,
                         const std::vector<int>& sizes, Eigen::Index n, int k,
                         std::uint64_t seed) {
  std::vector<double> extent;
  for (const auto& s : samples)
    for (const auto* line : {&s.history, &s.future})
      for (const Vec2& p : *line) extent.push_back(std::max(std::abs(p.x), std::abs(p.y)));
  std::sort(extent.begin(), extent.end());
  const double reach = std::max(2.0, extent.empty() ? 2.0 : extent[extent.size() * 98 / 100] * 1.1);
  const int cols = k <= 2 ? k : (k <= 4 ? 2 : (k <= 6 ? 3 : 4));
  const int rows = (k + cols - 1) / cols;
  const double right_x = map.x + map.w + 70;
  const double cell_w = (a.width - right_x - 10) / cols;
  const double cell_h = (a.height - top - 10) / rows;
  const double side = std::max(40.0, std::min(cell_w - 70, cell_h - 70));
  constexpr int kMaxLines = 60;
  std::mt19937_64 rng(derive_seed(seed, "tsne_panels"));
  for (int c = 0; c < k; ++c) {
    ChartArea p;
    p.x = right_x + (c % cols) * cell_w + 50;
    p.y = top + 20 + (c / cols) * cell_h + 18;
    p.w = p.h = side;
    p.x_lo = p.y_lo = -reach;
    p.x_hi = p.y_hi = reach;
    const auto ticks = drawing::nice_ticks(-reach, reach, 4);
    drawing::draw_axes(cr, p, ticks, ticks, "x (m)", "y (m)",
                       "cluster " + std::to_string(c) + " (" + std::to_string(sizes[c]) + ")");
    drawing::set_colour(cr, drawing::category_colour(c));
    cairo_rectangle(cr, p.x - 1.5, p.y - 1.5, p.w + 3, p.h + 3);
    cairo_set_line_width(cr, 3.0);
    cairo_stroke(cr);
    std::vector<std::size_t> members;
    for (Eigen::Index i = 0; i < n; ++i)
      if (clusters.labels[i] == c) members.push_back(i);
    std::shuffle(members.begin(), members.end(), rng);
    if (members.size() > kMaxLines) members.resize(kMaxLines);
    cairo_save(cr);
    cairo_rectangle(cr, p.x, p.y, p.w, p.h);
    cairo_clip(cr);
    cairo_set_line_width(cr, 1.4);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (std::size_t i : members) {
      drawing::set_colour(cr, drawing::hex(0x1f5fd0), 0.45);
      stroke_line(cr, p, samples[i].history);
      drawing::set_colour(cr, drawing::hex(0xd62728), 0.45);
      stroke_line(cr, p, samples[i].future);
    }
    cairo_arc(cr, p.px(0), p.py(0), 3.0, 0, 2 * M_PI);
    drawing::set_colour(cr, drawing::hex(0x111111));
    cairo_fill(cr);
    cairo_restore(cr);
  }
}

void run_tsne(const TsneArgs& a) {
  check_args(a);
  drawing::LoadedPolicy policy = drawing::load_policy(a.path);
  setup_logging(policy.config.log.level);
  if (policy.config.algo.name != AlgoKind::gin || policy.config.model.encoder == EncoderKind::hmm)
    throw UsageError("gin tsne needs a GIN run (its social context Z); '" + a.path + "' is " +
                     policy.agent->name());
  const int episodes = a.episodes > 0 ? a.episodes : policy.config.eval.episodes;
  bool has_future = false;
  std::vector<ContextSample> samples = collect_samples(a, policy, episodes, has_future);
  const std::size_t collected = samples.size();
  if (collected < 10)
    throw DataError("gin tsne: only " + std::to_string(collected) + " context vectors in " +
                    std::to_string(episodes) + " episodes (need 10; try more --episodes)");
  if (samples.size() > static_cast<std::size_t>(a.max_points)) {
    std::mt19937_64 rng(derive_seed(policy.config.seed, "tsne_subsample"));
    std::shuffle(samples.begin(), samples.end(), rng);
    samples.resize(a.max_points);
  }
  const Eigen::Index n = static_cast<Eigen::Index>(samples.size());
  const Eigen::MatrixXd z = context_matrix(samples);
  TsneOptions options;
  options.perplexity = a.perplexity;
  options.iterations = a.iterations;
  options.seed = derive_seed(policy.config.seed, "tsne");
  const TsneResult embedded = tsne(z, options);
  const int k = std::min<int>(a.clusters, static_cast<int>(n));
  const KMeansResult clusters =
      kmeans(embedded.embedding, k, derive_seed(policy.config.seed, "kmeans"));
  std::vector<int> sizes(k, 0);
  for (int l : clusters.labels) sizes[l] += 1;

  // Layout: the map on the left (square), the trajectory panels on the right.
  drawing::Canvas canvas = drawing::Canvas::for_file(a.out, a.width, a.height);
  cairo_t* cr = canvas.cr();
  canvas.clear(drawing::hex(0xf7f7f7));
  const double top = 78;
  draw_title(cr, a, policy, embedded, n, episodes, k, has_future);
  const ChartArea map = draw_map(cr, a, top, embedded, clusters, n, k);
  draw_cluster_panels(cr, a, top, map, samples, clusters, sizes, n, k, policy.config.seed);
  canvas.save(a.out);
  std::cout << "wrote " << a.out << " (" << a.width << "x" << a.height << ", " << n << " of "
            << collected << " context vectors, " << k << " clusters, KL " << embedded.kl.front()
            << " at iteration " << embedded.kl_iterations.front() << " -> " << embedded.kl.back()
            << " at " << embedded.kl_iterations.back() << ")\n";
}

}  // namespace

void add_tsne_command(CLI::App& app) {
  auto args = std::make_shared<TsneArgs>();
  auto* cmd = app.add_subcommand(
      "tsne", "social-context map (paper Fig. 7): t-SNE of Z over evaluation episodes, clustered");
  add_run_or_checkpoint_arg(*cmd, args->path, "GIN run directory");
  cmd->add_option("--out", args->out, "FILE.png or FILE.svg")->required();
  cmd->add_option("--episodes", args->episodes,
                  "evaluation episodes to collect Z from (default eval.episodes)");
  cmd->add_option("--clusters", args->clusters, "k-means clusters on the embedding (default 6)");
  cmd->add_option("--max-points", args->max_points,
                  "embed at most this many vectors, a seeded sample (default 1500)");
  cmd->add_option("--perplexity", args->perplexity, "t-SNE perplexity (default 30)");
  cmd->add_option("--iterations", args->iterations, "t-SNE iterations (default 1000)");
  cmd->add_flag("--with-ego", args->with_ego, "also embed the ego's own Z");
  cmd->add_option("--width", args->width, "pixels (default 1500)");
  cmd->add_option("--height", args->height, "pixels (default 820)");
  cmd->callback([args]() { run_tsne(*args); });
}

}  // namespace gin::experiments
