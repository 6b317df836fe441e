#include "experiments/commands/render_frame.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "experiments/drawing/canvas.h"
#include "experiments/drawing/episode.h"
#include "gin/config.h"
#include "gin/geometry/box.h"

namespace gin::experiments::render {
namespace {

using drawing::Align;
using drawing::Rgb;
using drawing::TextStyle;

const Rgb kBackground = drawing::hex(0xeef0eb);
const Rgb kAsphalt = drawing::hex(0xc6c6c6);
const Rgb kLaneBorder = drawing::hex(0xffffff);
const Rgb kRoute = drawing::hex(0x9467bd);
const Rgb kEgo = drawing::hex(0xd62728);
const Rgb kOther = drawing::hex(0x6b6b6b);
const Rgb kOtherOutsideGraph = drawing::hex(0xa9a9a9);
const Rgb kSafetyBox = drawing::hex(0x1f5fd0);
const Rgb kPrediction = drawing::hex(0x1a9e3a);
const Rgb kHazard = drawing::hex(0xff7f0e);
const Rgb kText = drawing::hex(0x1a1a1a);

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

void box_path(cairo_t* cr, const geometry::OrientedBox& b) {
  const auto c = b.corners();
  cairo_move_to(cr, c[0].x, c[0].y);
  for (int i = 1; i < 4; ++i) cairo_line_to(cr, c[i].x, c[i].y);
  cairo_close_path(cr);
}

void polyline_path(cairo_t* cr, const Polyline& line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, line[i].x, line[i].y);
    else
      cairo_line_to(cr, line[i].x, line[i].y);
  }
}

/// Offset of a polyline by `d` to its left (per-vertex averaged normals).
Polyline offset_left(const Polyline& line, double d) {
  Polyline out;
  const std::size_t n = line.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = line[i == 0 ? 0 : i - 1], b = line[i == n - 1 ? n - 1 : i + 1];
    double tx = b.x - a.x, ty = b.y - a.y;
    const double len = std::hypot(tx, ty);
    if (len < 1e-9) continue;
    tx /= len;
    ty /= len;
    out.push_back({line[i].x - ty * d, line[i].y + tx * d});
  }
  return out;
}

bool near_view(const Polyline& line, Vec2 centre, double radius) {
  for (const Vec2& p : line)
    if (std::abs(p.x - centre.x) < radius && std::abs(p.y - centre.y) < radius) return true;
  for (std::size_t i = 1; i < line.size(); ++i) {  // a long straight segment through the view
    const Vec2 a = line[i - 1], b = line[i];
    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    const double t =
        l2 > 0 ? std::clamp(((centre.x - a.x) * dx + (centre.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
    if (std::hypot(a.x + t * dx - centre.x, a.y + t * dy - centre.y) < radius) return true;
  }
  return false;
}

std::string hazard_cases(const geometry::VehicleHazard& h) {
  std::string s;
  auto add = [&](bool on, const char* name) {
    if (on) s += (s.empty() ? "" : ", ") + std::string(name);
  };
  add(h.box_box, "box/box");
  add(h.box_path, "box/path");
  add(h.path_box, "path/box");
  add(h.path_path, "path/path");
  return s;
}

/// A rounded white panel behind text.
void panel(cairo_t* cr, double x, double y, double w, double h) {
  const double r = 6;
  cairo_new_sub_path(cr);
  cairo_arc(cr, x + w - r, y + r, r, -M_PI / 2, 0);
  cairo_arc(cr, x + w - r, y + h - r, r, 0, M_PI / 2);
  cairo_arc(cr, x + r, y + h - r, r, M_PI / 2, M_PI);
  cairo_arc(cr, x + r, y + r, r, M_PI, 3 * M_PI / 2);
  cairo_close_path(cr);
  drawing::set_colour(cr, drawing::hex(0xffffff), 0.88);
  cairo_fill_preserve(cr);
  drawing::set_colour(cr, drawing::hex(0x999999));
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

/// What one frame is drawn in: the cairo context in world metres (after begin_world), the
/// ego at the centre, and which vehicles are graph nodes or fired the hazard.
struct FrameView {
  cairo_t* cr;
  double w, h;    ///< canvas size, px
  double scale;   ///< px per metre
  double px;      ///< one pixel in metres
  double radius;  ///< what is farther from the ego than this (m) is not drawn
  const AgentState& ego;
  const drawing::RecordedStep& step;

  Vec2 centre() const { return {ego.x, ego.y}; }
  Vec2 to_px(Vec2 p) const {
    return {w / 2 + (p.x - ego.x) * scale, h / 2 - (p.y - ego.y) * scale};
  }
  bool in_graph(std::int64_t id) const {
    if (!step.has_prediction) return true;
    return std::find(step.prediction.ids.begin(), step.prediction.ids.end(), id) !=
           step.prediction.ids.end();
  }
  const geometry::VehicleHazard* hazard_of(std::int64_t id) const {
    for (std::size_t i = 0; i < step.hazard_ids.size() && i < step.hazard.vehicles.size(); ++i)
      if (step.hazard_ids[i] == id && step.hazard.vehicles[i].any())
        return &step.hazard.vehicles[i];
    return nullptr;
  }
};

/// Asphalt of each lane's width, then white lane borders (normal lanes only); the global route
/// and the goal.
void draw_road(const FrameView& v, const drawing::RecordedEpisode& episode) {
  cairo_t* cr = v.cr;
  drawing::set_colour(cr, kAsphalt);
  for (const auto& lane : episode.lanes) {
    if (lane.shape.size() < 2 || !near_view(lane.shape, v.centre(), v.radius)) continue;
    cairo_set_line_cap(cr, lane.internal ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
    cairo_set_line_width(cr, std::max(lane.width, 1.0));
    polyline_path(cr, lane.shape);
    cairo_stroke(cr);
  }
  drawing::set_colour(cr, kLaneBorder, 0.9);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_line_width(cr, 1.2 * v.px);
  for (const auto& lane : episode.lanes) {
    if (lane.internal || lane.shape.size() < 2 || !near_view(lane.shape, v.centre(), v.radius))
      continue;
    for (double side : {-0.5, 0.5}) {
      polyline_path(cr, offset_left(lane.shape, side * lane.width));
      cairo_stroke(cr);
    }
  }
  if (episode.route.size() > 1) {
    drawing::set_colour(cr, kRoute, 0.4);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_width(cr, 1.0);
    polyline_path(cr, episode.route);
    cairo_stroke(cr);
    const Vec2 goal = episode.route.back();
    drawing::set_colour(cr, kRoute);
    cairo_set_line_width(cr, 3 * v.px);
    cairo_arc(cr, goal.x, goal.y, 3.5, 0, 2 * M_PI);
    cairo_stroke(cr);
  }
}

/// Hazard boxes with their margins (blue; orange where Eq. 8 fired).
void draw_hazard_boxes(const FrameView& v, const FeatureOptions& f) {
  auto safety_box = [&](const AgentState& a, bool fired) {
    box_path(v.cr, geometry::hazard_box(a, f.eps_length, f.eps_width, f.margin_speed));
    drawing::set_colour(v.cr, fired ? kHazard : kSafetyBox, 0.95);
    cairo_set_line_width(v.cr, (fired ? 3.0 : 1.6) * v.px);
    cairo_stroke(v.cr);
  };
  for (const AgentState& a : v.step.frame.agents) safety_box(a, v.hazard_of(a.id) != nullptr);
  safety_box(v.ego, v.step.hazard.hazard);
}

/// Predicted trajectories (green), from each vehicle's current position.
void draw_predictions(const FrameView& v) {
  if (!v.step.has_prediction) return;
  cairo_t* cr = v.cr;
  for (const auto& line : v.step.prediction.future) {
    if (line.size() < 2) continue;
    Polyline world;
    for (const Vec2& q : line) world.push_back(drawing::ego_to_world(v.ego, q));
    drawing::set_colour(cr, kPrediction);
    cairo_set_line_width(cr, 2.2 * v.px);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    polyline_path(cr, world);
    cairo_stroke(cr);
    for (std::size_t k = 1; k < world.size(); ++k) {
      cairo_arc(cr, world[k].x, world[k].y, 2.2 * v.px, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
}

/// One vehicle's box, with a light triangle at the front showing the heading.
void draw_vehicle(const FrameView& v, const AgentState& a, Rgb colour) {
  cairo_t* cr = v.cr;
  const auto b = geometry::box_from_agent(a);
  box_path(cr, b);
  drawing::set_colour(cr, colour);
  cairo_fill_preserve(cr);
  drawing::set_colour(cr, drawing::hex(0x222222));
  cairo_set_line_width(cr, 1.0 * v.px);
  cairo_stroke(cr);
  const Vec2 u = b.axis_length(), s = b.axis_width();
  const double l = b.half_length, hw = b.half_width;
  cairo_move_to(cr, b.center.x + u.x * l * 0.92, b.center.y + u.y * l * 0.92);
  cairo_line_to(cr, b.center.x + u.x * l * 0.45 + s.x * hw * 0.7,
                b.center.y + u.y * l * 0.45 + s.y * hw * 0.7);
  cairo_line_to(cr, b.center.x + u.x * l * 0.45 - s.x * hw * 0.7,
                b.center.y + u.y * l * 0.45 - s.y * hw * 0.7);
  cairo_close_path(cr);
  drawing::set_colour(cr, drawing::hex(0xffffff), 0.75);
  cairo_fill(cr);
}

void draw_vehicles(const FrameView& v) {
  for (const AgentState& a : v.step.frame.agents)
    draw_vehicle(v, a,
                 v.hazard_of(a.id) ? kHazard : (v.in_graph(a.id) ? kOther : kOtherOutsideGraph));
  draw_vehicle(v, v.ego, kEgo);
}

/// Pixel space: the Eq. 8 cases beside each vehicle that fired.
void draw_hazard_labels(const FrameView& v) {
  const TextStyle small{12.0, true, drawing::hex(0xb35400)};
  for (const AgentState& a : v.step.frame.agents) {
    const auto* hz = v.hazard_of(a.id);
    if (!hz) continue;
    const Vec2 p = v.to_px({a.x, a.y});
    const std::string label = hazard_cases(*hz);
    const double tw = drawing::text_width(v.cr, label, small);
    drawing::set_colour(v.cr, drawing::hex(0xffffff), 0.85);
    cairo_rectangle(v.cr, p.x + 14, p.y - 22, tw + 8, 17);
    cairo_fill(v.cr);
    drawing::draw_text(v.cr, p.x + 18, p.y - 13, label, small);
  }
}

/// The caption (top left): step and time, speed, reward, cost, return, route progress, the
/// hazard and why the episode ended.
void draw_caption(const FrameView& v, const FrameContext& ctx) {
  const drawing::RecordedStep& step = v.step;
  const TextStyle bold{15.0, true, kText};
  const TextStyle normal{14.0, false, kText};
  std::vector<std::pair<std::string, TextStyle>> lines;
  std::string step_text = "step " + std::to_string(step.index);
  if (ctx.total_frames > 0) step_text += " / " + std::to_string(ctx.total_frames - 1);
  step_text += fmt("   t = %.1f s", step.frame.time);
  lines.push_back({ctx.title + "   " + step_text, bold});
  std::string l2 = fmt("speed %.1f m/s", step.speed);
  l2 += step.index == 0 ? "   reward -   cost -"
                        : fmt("   reward %+.2f", step.reward) + fmt("   cost %.2f", step.cost);
  l2 += fmt("   return %.1f", step.episode_return);
  if (ctx.episode->route_length > 0)
    l2 += fmt("   route %.0f", step.route_progress) + fmt(" / %.0f m", ctx.episode->route_length);
  lines.push_back({l2, normal});
  int fired = 0;
  for (const auto& h : step.hazard.vehicles) fired += h.any() ? 1 : 0;
  std::string l3 = step.has_prediction ? "Eq. 8 hazard (boxes + predicted paths): "
                                       : "Eq. 8 hazard (boxes only, no predictor): ";
  l3 += step.hazard.hazard ? std::to_string(fired) + " vehicle" + (fired == 1 ? "" : "s") : "none";
  lines.push_back({l3, TextStyle{14.0, step.hazard.hazard,
                                 step.hazard.hazard ? drawing::hex(0xb35400) : kText}});
  if (!step.reason.empty())
    lines.push_back(
        {"episode ended: " + step.reason + fmt("  (cost %.2f in total)", step.episode_cost),
         TextStyle{15.0, true, kEgo}});
  double panel_w = 0;
  for (const auto& [text, style] : lines)
    panel_w = std::max(panel_w, drawing::text_width(v.cr, text, style));
  panel(v.cr, 8, 8, std::min(panel_w + 20, v.w - 16), 12 + 21.0 * lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i)
    drawing::draw_text(v.cr, 18, 8 + 17 + 21.0 * i, lines[i].first, lines[i].second);
}

/// The legend (bottom) and the scale bar (bottom right, above it).
void draw_legend(const FrameView& v, double view_metres) {
  cairo_t* cr = v.cr;
  const TextStyle key{12.5, false, kText};
  struct Item {
    std::string label;
    Rgb colour;
    int kind;  // 0 filled box, 1 outline, 2 line
  };
  const std::vector<Item> items = {{"ego", kEgo, 0},
                                   {"other vehicle", kOther, 0},
                                   {"not a graph node", kOtherOutsideGraph, 0},
                                   {"hazard box", kSafetyBox, 1},
                                   {"predicted path", kPrediction, 2},
                                   {"route", kRoute, 2},
                                   {"Eq. 8 fired", kHazard, 0}};
  double legend_w = 12;
  for (const auto& it : items) legend_w += 22 + drawing::text_width(cr, it.label, key) + 14;
  const double ly = v.h - 34;
  panel(cr, 8, ly, std::min(legend_w, v.w - 16), 26);
  double x = 18;
  for (const auto& it : items) {
    if (x > v.w - 40) break;
    drawing::set_colour(cr, it.colour, it.kind == 2 && it.colour.r == kRoute.r ? 0.6 : 1.0);
    if (it.kind == 0) {
      cairo_rectangle(cr, x, ly + 7, 16, 12);
      cairo_fill(cr);
    } else if (it.kind == 1) {
      cairo_set_line_width(cr, 2.0);
      cairo_rectangle(cr, x + 1, ly + 8, 14, 10);
      cairo_stroke(cr);
    } else {
      cairo_set_line_width(cr, 3.0);
      cairo_move_to(cr, x, ly + 13);
      cairo_line_to(cr, x + 16, ly + 13);
      cairo_stroke(cr);
    }
    drawing::draw_text(cr, x + 22, ly + 13, it.label, key);
    x += 22 + drawing::text_width(cr, it.label, key) + 14;
  }
  const double bar_m = view_metres >= 40 ? 10.0 : 5.0;
  const double bar_px = bar_m * v.scale;
  const double bx = v.w - 20 - bar_px, by = ly - 16;
  drawing::set_colour(cr, kText);
  cairo_set_line_width(cr, 3.0);
  cairo_move_to(cr, bx, by);
  cairo_line_to(cr, bx + bar_px, by);
  cairo_stroke(cr);
  drawing::draw_text(cr, bx + bar_px / 2, by - 11, fmt("%.0f m", bar_m),
                     TextStyle{12.0, true, kText}, Align::kCenter);
}

}  // namespace

/// One frame: the world around the ego (road, hazard boxes, predictions, vehicles), then the
/// pixel-space overlays.
void draw_frame(drawing::Canvas& canvas, const FrameContext& ctx,
                const drawing::RecordedStep& step) {
  cairo_t* cr = canvas.cr();
  const double w = canvas.width(), h = canvas.height();
  const double scale = w / ctx.view;
  const FrameView v{cr,  w, h, scale, 1.0 / scale, 0.75 * std::max(w, h) / scale, step.frame.ego,
                    step};
  canvas.clear(kBackground);

  cairo_save(cr);
  cairo_translate(cr, w / 2, h / 2);
  cairo_scale(cr, scale, -scale);
  cairo_translate(cr, -v.ego.x, -v.ego.y);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  draw_road(v, *ctx.episode);
  draw_hazard_boxes(v, ctx.config->features);
  draw_predictions(v);
  draw_vehicles(v);
  cairo_restore(cr);

  draw_hazard_labels(v);
  draw_caption(v, ctx);
  draw_legend(v, ctx.view);
}

}  // namespace gin::experiments::render
