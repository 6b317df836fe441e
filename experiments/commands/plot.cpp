// `gin plot RUN_DIR... --out FILE.png|FILE.svg [--metric M]... [--smooth N] [--no-train]`:
// learning curves of the paper's Fig. 6 kind. One colour per method (the method label of each
// run's config.yaml); the evaluation mean over runs as a solid line with markers and a shaded
// +-1 std band over runs; the training episodes (train.csv) as a thin moving average.
#include <cairo.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "experiments/commands/commands.h"
#include "experiments/drawing/canvas.h"
#include "experiments/run_dir.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin/metrics.h"

namespace gin::experiments {
namespace {

using drawing::Align;
using drawing::ChartArea;
using drawing::TextStyle;

/// A metric the plot knows: eval.csv column stem, train.csv column, labels.
struct MetricSpec {
  std::string name;
  std::string eval_column;   ///< "<name>_mean" or "ade"
  std::string train_column;  ///< "" when train.csv has no such column
  std::string title;
  std::string axis;
  bool unit_interval = false;  ///< a rate: the y axis is [0, 1]
};

const std::vector<MetricSpec>& metric_specs() {
  static const std::vector<MetricSpec> kSpecs = {
      {"success_rate", "success_rate_mean", "success", "Success rate", "success rate", true},
      {"distance", "distance_mean", "distance", "Distance along the route", "distance (m)", false},
      {"return", "return_mean", "return", "Return", "return per episode", false},
      {"cost", "cost_mean", "cost", "Cost", "cost per episode", false},
      {"collision_rate", "collision_rate_mean", "collision", "Collision rate", "collision rate",
       true},
      {"survival_step", "survival_step_mean", "steps", "Survival step", "episode length (steps)",
       false},
      {"success_step", "success_step_mean", "", "Success step", "steps to the goal", false},
      {"ade", "ade", "", "Prediction ADE", "ADE (m)", false},
      {"fde", "fde", "", "Prediction FDE", "FDE (m)", false},
      // The constraint and entropy terms, logged per training episode (train.csv) only: the
      // means over the episode's updates.
      {"kappa", "", "kappa", "kappa (cost multiplier)", "kappa", false},
      {"cvar_weight", "", "cvar_weight", "The actor's weight on CVaR", "weight", false},
      {"cvar", "", "cvar_mean", "CVaR of the cost-to-go", "CVaR", false},
      {"qc", "", "qc_mean", "Qc (mean cost-to-go)", "Qc", false},
      {"beta", "", "beta", "beta (entropy weight)", "beta", false},
      {"entropy", "", "entropy", "Policy entropy", "entropy", false},
  };
  return kSpecs;
}

const MetricSpec& find_metric(const std::string& name) {
  for (const auto& m : metric_specs())
    if (m.name == name) return m;
  std::string names;
  for (const auto& m : metric_specs()) names += (names.empty() ? "" : ", ") + m.name;
  throw UsageError("--metric '" + name + "': unknown (use one of " + names + ")");
}

/// x (env steps) -> y, sorted by x.
using Series = std::vector<std::pair<double, double>>;

/// Column `column` of a CSV against its "step" column; empty when either is missing.
Series read_series(const std::string& path, const std::string& column) {
  Series s;
  if (column.empty() || !std::filesystem::exists(path)) return s;
  const auto rows = read_csv(path);
  if (rows.size() < 2) return s;
  const auto& header = rows.front();
  const auto step_it = std::find(header.begin(), header.end(), "step");
  const auto value_it = std::find(header.begin(), header.end(), column);
  if (step_it == header.end() || value_it == header.end()) return s;
  const std::size_t xi = step_it - header.begin(), yi = value_it - header.begin();
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() <= std::max(xi, yi) || rows[r][yi].empty()) continue;
    try {
      const double x = std::stod(rows[r][xi]), y = std::stod(rows[r][yi]);
      if (std::isfinite(x) && std::isfinite(y)) s.emplace_back(x, y);
    } catch (const std::exception&) {
      throw DataError(path + ": row " + std::to_string(r + 1) + ": not a number in '" + column +
                      "'");
    }
  }
  std::stable_sort(s.begin(), s.end(), [](auto& a, auto& b) { return a.first < b.first; });
  return s;
}

/// Trailing moving average over `window` points (training episodes are noisy).
Series moving_average(const Series& s, int window) {
  Series out;
  double sum = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    sum += s[i].second;
    if (i >= static_cast<std::size_t>(window)) sum -= s[i - window].second;
    const double n = static_cast<double>(std::min<std::size_t>(i + 1, window));
    out.emplace_back(s[i].first, sum / n);
  }
  return out;
}

/// Linear interpolation inside the series' range; false outside it.
bool value_at(const Series& s, double x, double* y) {
  if (s.empty() || x < s.front().first - 1e-9 || x > s.back().first + 1e-9) return false;
  auto it = std::lower_bound(s.begin(), s.end(), x, [](auto& p, double v) { return p.first < v; });
  if (it == s.end()) it = std::prev(it);
  if (it == s.begin() || std::abs(it->first - x) < 1e-9) {
    *y = it->second;
    return true;
  }
  const auto& b = *it;
  const auto& a = *std::prev(it);
  const double t = (x - a.first) / (b.first - a.first);
  *y = a.second + t * (b.second - a.second);
  return true;
}

/// Mean and std over the runs that cover each grid point.
struct Band {
  std::vector<double> x, mean, std;
  std::vector<int> count;
};

Band aggregate_runs(const std::vector<Series>& runs, const std::vector<double>& grid) {
  Band band;
  for (double x : grid) {
    std::vector<double> values;
    for (const auto& s : runs) {
      double y;
      if (value_at(s, x, &y)) values.push_back(y);
    }
    if (values.empty()) continue;
    const MeanStd m = mean_std(values);
    band.x.push_back(x);
    band.mean.push_back(m.mean);
    band.std.push_back(values.size() > 1 ? m.std : 0.0);
    band.count.push_back(static_cast<int>(values.size()));
  }
  return band;
}

struct MethodData {
  std::string label;
  int runs = 0;
  std::map<std::string, std::vector<Series>> eval, train;  ///< metric -> one series per run
};

struct PlotArgs {
  std::vector<std::string> runs;
  std::string out;
  std::vector<std::string> metrics;
  int smooth = 20;
  bool no_train = false;
  int width = 1200;
  int height = 0;
};

void draw_polyline(cairo_t* cr, const ChartArea& a, const std::vector<double>& x,
                   const std::vector<double>& y) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, a.px(x[i]), a.py(y[i]));
    else
      cairo_line_to(cr, a.px(x[i]), a.py(y[i]));
  }
}

/// Reads the metrics' series of every run, grouped by method label (in order of appearance).
std::vector<MethodData> read_methods(const PlotArgs& a,
                                     const std::vector<const MetricSpec*>& metrics) {
  std::vector<MethodData> methods;
  std::vector<std::string> without_eval;
  for (const auto& path : a.runs) {
    const RunDirectory run = RunDirectory::open(path);
    const Config config = load_config(run.config());
    const std::string label = config.method_label();
    auto it =
        std::find_if(methods.begin(), methods.end(), [&](auto& m) { return m.label == label; });
    if (it == methods.end()) {
      methods.emplace_back();
      methods.back().label = label;
      it = std::prev(methods.end());
    }
    it->runs += 1;
    bool any = false, wants_eval = false;
    for (const MetricSpec* m : metrics) {
      Series e = read_series(run.eval_csv(), m->eval_column);
      any = any || !e.empty();
      wants_eval = wants_eval || !m->eval_column.empty();
      if (!e.empty()) it->eval[m->name].push_back(std::move(e));
      if (!a.no_train) {
        Series t = read_series(run.train_csv(), m->train_column);
        if (!t.empty()) it->train[m->name].push_back(moving_average(t, a.smooth));
      }
    }
    if (!any && wants_eval) without_eval.push_back(path);
  }
  for (const auto& p : without_eval)
    std::cerr << "gin plot: " << p << ": no evaluation rows (eval.csv)\n";
  bool anything = false;
  for (const auto& m : methods) anything = anything || !m.eval.empty() || !m.train.empty();
  if (!anything) throw DataError("gin plot: no evaluation or training rows in any of the runs");
  return methods;
}

int total_runs(const std::vector<MethodData>& methods) {
  int n = 0;
  for (const auto& m : methods) n += m.runs;
  return n;
}

/// The header: title, one swatch per method, then the key to the line styles.
void draw_header(cairo_t* cr, const std::vector<MethodData>& methods, const PlotArgs& a) {
  const int runs = total_runs(methods);
  drawing::draw_text(cr, 20, 22,
                     "Learning curves (" + std::to_string(runs) + " run" + (runs == 1 ? "" : "s") +
                         ", " + std::to_string(methods.size()) + " method" +
                         (methods.size() == 1 ? "" : "s") + ")",
                     TextStyle{18.0, true, drawing::hex(0x111111)});
  double lx = 20;
  const TextStyle legend{13.0, false, drawing::hex(0x222222)};
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const auto colour = drawing::category_colour(static_cast<int>(i));
    drawing::set_colour(cr, colour, 0.25);
    cairo_rectangle(cr, lx, 44, 28, 14);
    cairo_fill(cr);
    drawing::set_colour(cr, colour);
    cairo_set_line_width(cr, 2.5);
    cairo_move_to(cr, lx, 51);
    cairo_line_to(cr, lx + 28, 51);
    cairo_stroke(cr);
    const std::string text = methods[i].label + " (" + std::to_string(methods[i].runs) + " run" +
                             (methods[i].runs == 1 ? ")" : "s)");
    drawing::draw_text(cr, lx + 34, 51, text, legend);
    lx += 34 + drawing::text_width(cr, text, legend) + 22;
  }
  const std::string key =
      "thick line and dots: deterministic evaluation, mean over runs; band: \u00b11 std over runs" +
      std::string(a.no_train ? ""
                             : "; thin line: training episodes, moving average of " +
                                   std::to_string(a.smooth));
  drawing::draw_text(cr, 20, 74, key, TextStyle{12.0, false, drawing::hex(0x555555)});
}

/// The last environment step of any series (the x range shared by every panel).
double last_step(const std::vector<MethodData>& methods) {
  double x_max = 0.0;
  for (const auto& m : methods)
    for (const auto* source : {&m.eval, &m.train})
      for (const auto& [name, runs] : *source)
        for (const auto& s : runs)
          if (!s.empty()) x_max = std::max(x_max, s.back().first);
  return x_max > 0 ? x_max : 1.0;
}

/// One metric's curves, aggregated over runs per method, and the y range they span.
struct PanelData {
  std::vector<Band> eval, train;  ///< per method
  double y_lo = INFINITY, y_hi = -INFINITY;
};

PanelData aggregate_panel(const std::vector<MethodData>& methods, const MetricSpec& spec,
                          double x_max) {
  PanelData d;
  d.eval.resize(methods.size());
  d.train.resize(methods.size());
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const auto e = methods[i].eval.find(spec.name);
    if (e != methods[i].eval.end()) {
      std::vector<double> grid;
      for (const auto& s : e->second)
        for (const auto& p : s) grid.push_back(p.first);
      std::sort(grid.begin(), grid.end());
      grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
      d.eval[i] = aggregate_runs(e->second, grid);
      for (std::size_t j = 0; j < d.eval[i].x.size(); ++j) {
        d.y_lo = std::min(d.y_lo, d.eval[i].mean[j] - d.eval[i].std[j]);
        d.y_hi = std::max(d.y_hi, d.eval[i].mean[j] + d.eval[i].std[j]);
      }
    }
    const auto t = methods[i].train.find(spec.name);
    if (t != methods[i].train.end()) {
      constexpr int kGridPoints = 240;
      std::vector<double> grid;
      for (int j = 0; j <= kGridPoints; ++j) grid.push_back(x_max * j / kGridPoints);
      d.train[i] = aggregate_runs(t->second, grid);
      for (double v : d.train[i].mean) {
        d.y_lo = std::min(d.y_lo, v);
        d.y_hi = std::max(d.y_hi, v);
      }
    }
  }
  return d;
}

/// The y axis range for values in [lo, hi]: [0, 1] for rates, padded otherwise, starting at 0
/// when zero is close or nothing is negative.
std::pair<double, double> y_range(const MetricSpec& spec, double lo, double hi) {
  if (spec.unit_interval || !std::isfinite(lo)) return {0.0, 1.0};
  const bool non_negative = lo >= 0.0;  // costs, distances: no negative axis
  const double pad = std::max(1e-6, 0.06 * (hi - lo));
  if (hi - lo < 1e-9) {
    lo -= std::max(1.0, std::abs(lo) * 0.1);
    hi += std::max(1.0, std::abs(hi) * 0.1);
  } else {
    lo -= pad;
    hi += pad;
  }
  if (lo > 0 && lo < 0.25 * (hi - lo)) lo = 0.0;  // show zero when it is close
  if (non_negative) lo = std::max(0.0, lo);
  return {lo, hi};
}

/// One method's curves in a panel: the thin training line, the evaluation band, mean and dots.
void draw_method_curves(cairo_t* cr, const ChartArea& area, const Band& t, const Band& e,
                        drawing::Rgb colour) {
  if (t.x.size() > 1) {
    drawing::set_colour(cr, colour, 0.55);
    cairo_set_line_width(cr, 1.2);
    draw_polyline(cr, area, t.x, t.mean);
    cairo_stroke(cr);
  }
  if (e.x.empty()) return;
  if (e.x.size() > 1) {
    std::vector<double> upper(e.x.size()), lower(e.x.size());
    for (std::size_t j = 0; j < e.x.size(); ++j) {
      upper[j] = e.mean[j] + e.std[j];
      lower[j] = e.mean[j] - e.std[j];
    }
    draw_polyline(cr, area, e.x, upper);
    for (std::size_t j = e.x.size(); j-- > 0;)
      cairo_line_to(cr, area.px(e.x[j]), area.py(lower[j]));
    cairo_close_path(cr);
    drawing::set_colour(cr, colour, 0.2);
    cairo_fill(cr);
    drawing::set_colour(cr, colour);
    cairo_set_line_width(cr, 2.6);
    draw_polyline(cr, area, e.x, e.mean);
    cairo_stroke(cr);
  }
  for (std::size_t j = 0; j < e.x.size(); ++j) {
    if (e.x.size() == 1 && e.std[j] > 0) {  // a single evaluation: an error bar
      drawing::set_colour(cr, colour);
      cairo_set_line_width(cr, 1.5);
      cairo_move_to(cr, area.px(e.x[j]), area.py(e.mean[j] - e.std[j]));
      cairo_line_to(cr, area.px(e.x[j]), area.py(e.mean[j] + e.std[j]));
      cairo_stroke(cr);
    }
    cairo_arc(cr, area.px(e.x[j]), area.py(e.mean[j]), 3.5, 0, 2 * M_PI);
    drawing::set_colour(cr, colour);
    cairo_fill_preserve(cr);
    drawing::set_colour(cr, drawing::hex(0xffffff));
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }
}

/// One metric's panel: axes, then every method's curves clipped to the chart.
void draw_panel(cairo_t* cr, ChartArea area, const std::vector<MethodData>& methods,
                const MetricSpec& spec, double x_max) {
  const PanelData d = aggregate_panel(methods, spec, x_max);
  const auto [y_lo, y_hi] = y_range(spec, d.y_lo, d.y_hi);
  const auto y_ticks = drawing::nice_ticks(y_lo, y_hi, 5);
  const auto x_ticks = drawing::nice_ticks(0.0, x_max, 6);
  area.x_lo = 0.0;
  area.x_hi = std::max(x_max, x_ticks.back());
  area.y_lo = spec.unit_interval ? 0.0 : std::min(y_lo, y_ticks.front());
  area.y_hi = spec.unit_interval ? 1.0 : std::max(y_hi, y_ticks.back());
  drawing::draw_axes(cr, area, x_ticks, y_ticks, "environment steps", spec.axis, spec.title);
  cairo_save(cr);
  cairo_rectangle(cr, area.x, area.y, area.w, area.h);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t i = 0; i < methods.size(); ++i)
    draw_method_curves(cr, area, d.train[i], d.eval[i],
                       drawing::category_colour(static_cast<int>(i)));
  cairo_restore(cr);
}

void run_plot(const PlotArgs& a) {
  drawing::image_format(a.out, {drawing::ImageFormat::kPng, drawing::ImageFormat::kSvg});
  if (a.smooth < 1) throw UsageError("--smooth must be at least 1 episode");
  std::vector<const MetricSpec*> metrics;
  for (const auto& m : a.metrics) metrics.push_back(&find_metric(m));
  if (metrics.empty()) throw UsageError("--metric: give at least one metric");
  const std::vector<MethodData> methods = read_methods(a, metrics);

  const int cols = metrics.size() > 1 ? 2 : 1;
  const int rows = static_cast<int>((metrics.size() + cols - 1) / cols);
  constexpr double kHeader = 92.0;
  constexpr double kCellHeight = 360.0;
  const int width = a.width;
  const int height = a.height > 0 ? a.height : static_cast<int>(kHeader + rows * kCellHeight);
  if (width < 300 || height < 200)
    throw UsageError("--width/--height: the plot needs at least 300x200 pixels");

  drawing::Canvas canvas = drawing::Canvas::for_file(a.out, width, height);
  cairo_t* cr = canvas.cr();
  canvas.clear(drawing::hex(0xf7f7f7));
  draw_header(cr, methods, a);
  const double x_max = last_step(methods);
  const double cell_w = static_cast<double>(width) / cols;
  const double cell_h = (height - kHeader) / rows;
  for (std::size_t k = 0; k < metrics.size(); ++k) {
    ChartArea area;
    area.x = (k % cols) * cell_w + 82;
    area.y = kHeader + (k / cols) * cell_h + 34;
    area.w = cell_w - 82 - 24;
    area.h = cell_h - 34 - 56;
    draw_panel(cr, area, methods, *metrics[k], x_max);
  }
  canvas.save(a.out);
  const int runs = total_runs(methods);
  std::cout << "wrote " << a.out << " (" << width << "x" << height << ", " << methods.size()
            << " method" << (methods.size() == 1 ? "" : "s") << ", " << runs << " run"
            << (runs == 1 ? "" : "s") << ")\n";
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto args = std::make_shared<PlotArgs>();
  auto* cmd = app.add_subcommand(
      "plot",
      "learning curves: evaluation mean with a +-1 std band over runs, one colour per method");
  cmd->add_option("RUN_DIR", args->runs, "run directories (grouped by their method label)")
      ->required();
  cmd->add_option("--out", args->out, "picture to write: FILE.png or FILE.svg")->required();
  cmd->add_option(
      "--metric", args->metrics,
      "metrics, one panel each (default success_rate distance return cost; also "
      "collision_rate survival_step success_step ade fde; from the training episodes only: "
      "kappa cvar_weight cvar qc beta entropy)");
  cmd->add_option("--smooth", args->smooth,
                  "training curve: moving average over N episodes (default 20)");
  cmd->add_flag("--no-train", args->no_train, "draw the evaluation curves only");
  cmd->add_option("--width", args->width, "pixels (default 1200)");
  cmd->add_option("--height", args->height, "pixels (default 92 + 360 per row of two panels)");
  cmd->callback([args]() {
    if (args->metrics.empty()) args->metrics = {"success_rate", "distance", "return", "cost"};
    run_plot(*args);
  });
}

}  // namespace gin::experiments
