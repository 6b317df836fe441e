#include "experiments/drawing/canvas.h"

#include <cairo-svg.h>
#include <cairo.h>
#include <gif_lib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "gin/error.h"

namespace gin::drawing {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

const char* format_name(ImageFormat f) {
  switch (f) {
    case ImageFormat::kPng:
      return ".png";
    case ImageFormat::kSvg:
      return ".svg";
    case ImageFormat::kGif:
      return ".gif";
  }
  return "?";
}

void check_cairo(cairo_status_t status, const std::string& what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw Error(what + ": cairo: " + cairo_status_to_string(status));
}

void rename_into_place(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Error(path + ": cannot write the picture: " + ec.message());
  }
}

std::string temp_path(const std::string& path) { return path + ".tmp"; }

}  // namespace

ImageFormat image_format(const std::string& path, const std::vector<ImageFormat>& allowed) {
  const std::string ext = lower_extension(path);
  for (ImageFormat f : allowed)
    if (ext == format_name(f)) return f;
  std::string names;
  for (ImageFormat f : allowed) names += (names.empty() ? "" : ", ") + std::string(format_name(f));
  throw UsageError(path + ": unsupported picture format '" + ext + "' (use " + names + ")");
}

Rgb hex(std::uint32_t rgb) {
  return {((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0};
}

Rgb category_colour(int index) {
  static const std::uint32_t kTableau10[] = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd,
                                             0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};
  const int n = static_cast<int>(sizeof kTableau10 / sizeof kTableau10[0]);
  return hex(kTableau10[((index % n) + n) % n]);
}

Canvas::Canvas(int width, int height) : width_(width), height_(height) {
  GIN_CHECK(width > 0 && height > 0, "picture size must be positive");
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  check_cairo(cairo_surface_status(surface_), "image surface");
  cr_ = cairo_create(surface_);
  check_cairo(cairo_status(cr_), "drawing context");
}

Canvas Canvas::for_file(const std::string& path, int width, int height) {
  if (lower_extension(path) != ".svg") return Canvas(width, height);
  GIN_CHECK(width > 0 && height > 0, "picture size must be positive");
  Canvas c;
  c.width_ = width;
  c.height_ = height;
  c.svg_path_ = temp_path(path);
  c.surface_ = cairo_svg_surface_create(c.svg_path_.c_str(), width, height);
  check_cairo(cairo_surface_status(c.surface_), path);
  c.cr_ = cairo_create(c.surface_);
  check_cairo(cairo_status(c.cr_), path);
  return c;
}

void Canvas::release() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
  cr_ = nullptr;
  surface_ = nullptr;
}

Canvas::~Canvas() {
  const bool unsaved_svg = !svg_path_.empty() && surface_ != nullptr;
  release();
  if (unsaved_svg) {
    std::error_code ec;
    std::filesystem::remove(svg_path_, ec);
  }
}

Canvas::Canvas(Canvas&& o) noexcept { *this = std::move(o); }

Canvas& Canvas::operator=(Canvas&& o) noexcept {
  if (this != &o) {
    release();
    surface_ = o.surface_;
    cr_ = o.cr_;
    width_ = o.width_;
    height_ = o.height_;
    svg_path_ = std::move(o.svg_path_);
    o.surface_ = nullptr;
    o.cr_ = nullptr;
    o.svg_path_.clear();
  }
  return *this;
}

void Canvas::clear(Rgb colour) {
  cairo_save(cr_);
  set_colour(cr_, colour);
  cairo_paint(cr_);
  cairo_restore(cr_);
}

void Canvas::save(const std::string& path) {
  check_cairo(cairo_status(cr_), path);
  if (is_image()) {
    cairo_surface_flush(surface_);
    const std::string tmp = temp_path(path);
    check_cairo(cairo_surface_write_to_png(surface_, tmp.c_str()), path);
    rename_into_place(tmp, path);
    return;
  }
  cairo_surface_finish(surface_);
  check_cairo(cairo_surface_status(surface_), path);
  const std::string tmp = svg_path_;
  release();
  svg_path_.clear();
  rename_into_place(tmp, path);
}

std::uint32_t Canvas::pixel(int x, int y) const {
  GIN_CHECK(is_image(), "pixel() needs an image canvas");
  GIN_CHECK(x >= 0 && y >= 0 && x < width_ && y < height_, "pixel outside the canvas");
  cairo_surface_flush(surface_);
  const unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  std::uint32_t v;
  std::memcpy(&v, data + y * stride + 4 * x, 4);
  return v & 0xffffffu;  // premultiplied; opaque canvases are exact
}

void set_colour(cairo_t* cr, Rgb c, double alpha) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

namespace {
void select_font(cairo_t* cr, const TextStyle& style) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         style.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, style.size);
}
}  // namespace

double text_width(cairo_t* cr, const std::string& text, const TextStyle& style) {
  cairo_save(cr);
  select_font(cr, style);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_restore(cr);
  return e.x_advance;
}

void draw_text(cairo_t* cr, double x, double y, const std::string& text, const TextStyle& style,
               Align align, double angle) {
  cairo_save(cr);
  select_font(cr, style);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -angle);
  double dx = 0.0;
  if (align == Align::kCenter) dx = -e.x_advance / 2;
  if (align == Align::kRight) dx = -e.x_advance;
  // Vertical middle of the capitals: DejaVu Sans capitals are 0.73 em tall.
  cairo_move_to(cr, dx, 0.365 * style.size);
  set_colour(cr, style.colour);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1.0;
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  const double first = std::floor(lo / step + 1e-9);
  for (int i = 0; i < 1000; ++i) {
    const double v = (first + i) * step;
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    if (v >= hi - 1e-9 * step) break;
  }
  return ticks;
}

std::string tick_label(double value, double step) {
  char buf[32];
  auto fmt = [&](double v, double s, const char* suffix) {
    int decimals = 0;
    while (decimals < 6 &&
           std::abs(s * std::pow(10.0, decimals) - std::round(s * std::pow(10.0, decimals))) > 1e-6)
      ++decimals;
    std::snprintf(buf, sizeof buf, "%.*f%s", decimals, v, suffix);
    return std::string(buf);
  };
  if (std::abs(value) < 1e-12) return "0";
  if (step >= 1e6 || (std::abs(value) >= 1e6 && step >= 1e5))
    return fmt(value / 1e6, step / 1e6, "M");
  if (step >= 1e3) return fmt(value / 1e3, step / 1e3, "k");
  return fmt(value, step, "");
}

void draw_axes(cairo_t* cr, const ChartArea& a, const std::vector<double>& x_ticks,
               const std::vector<double>& y_ticks, const std::string& x_label,
               const std::string& y_label, const std::string& title) {
  const TextStyle tick{12.0, false, hex(0x444444)};
  const TextStyle label{13.0, false, hex(0x222222)};
  const TextStyle heading{15.0, true, hex(0x111111)};
  cairo_save(cr);
  set_colour(cr, hex(0xffffff));
  cairo_rectangle(cr, a.x, a.y, a.w, a.h);
  cairo_fill(cr);
  cairo_set_line_width(cr, 1.0);
  set_colour(cr, hex(0xe3e3e3));
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;
  for (double t : x_ticks) {
    const double px = std::round(a.px(t)) + 0.5;
    if (px < a.x - 0.5 || px > a.x + a.w + 0.5) continue;
    cairo_move_to(cr, px, a.y);
    cairo_line_to(cr, px, a.y + a.h);
  }
  for (double t : y_ticks) {
    const double py = std::round(a.py(t)) + 0.5;
    if (py < a.y - 0.5 || py > a.y + a.h + 0.5) continue;
    cairo_move_to(cr, a.x, py);
    cairo_line_to(cr, a.x + a.w, py);
  }
  cairo_stroke(cr);
  set_colour(cr, hex(0x555555));
  cairo_rectangle(cr, std::round(a.x) + 0.5, std::round(a.y) + 0.5, std::round(a.w),
                  std::round(a.h));
  cairo_stroke(cr);
  for (double t : x_ticks) {
    const double px = a.px(t);
    if (px < a.x - 0.5 || px > a.x + a.w + 0.5) continue;
    draw_text(cr, px, a.y + a.h + 12, tick_label(t, x_step), tick, Align::kCenter);
  }
  for (double t : y_ticks) {
    const double py = a.py(t);
    if (py < a.y - 0.5 || py > a.y + a.h + 0.5) continue;
    draw_text(cr, a.x - 6, py, tick_label(t, y_step), tick, Align::kRight);
  }
  if (!x_label.empty())
    draw_text(cr, a.x + a.w / 2, a.y + a.h + 32, x_label, label, Align::kCenter);
  if (!y_label.empty())
    draw_text(cr, a.x - 52, a.y + a.h / 2, y_label, label, Align::kCenter, M_PI / 2);
  if (!title.empty()) draw_text(cr, a.x, a.y - 14, title, heading, Align::kLeft);
  cairo_restore(cr);
}

// ---------------------------------------------------------------------------------------------
// GIF

struct GifWriter::Impl {
  GifFileType* gif = nullptr;
  std::string tmp;
  std::vector<GifByteType> r, g, b, indices;
};

namespace {
std::string gif_error(int code) {
  const char* s = GifErrorString(code);
  return s ? s : ("giflib error " + std::to_string(code));
}
}  // namespace

GifWriter::GifWriter(const std::string& path, int width, int height, int delay_centiseconds)
    : impl_(std::make_unique<Impl>()),
      path_(path),
      width_(width),
      height_(height),
      delay_(std::max(2, delay_centiseconds)) {
  GIN_CHECK(width > 0 && height > 0 && width < 65536 && height < 65536, "GIF size out of range");
  impl_->tmp = temp_path(path);
  int error = 0;
  impl_->gif = EGifOpenFileName(impl_->tmp.c_str(), false, &error);
  if (!impl_->gif) throw Error(path + ": cannot open for writing: " + gif_error(error));
  EGifSetGifVersion(impl_->gif, true);
  if (EGifPutScreenDesc(impl_->gif, width, height, 8, 0, nullptr) == GIF_ERROR)
    throw Error(path + ": " + gif_error(impl_->gif->Error));
  // NETSCAPE2.0 application extension: loop forever.
  unsigned char loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(impl_->gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(impl_->gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
      EGifPutExtensionBlock(impl_->gif, 3, loop) == GIF_ERROR ||
      EGifPutExtensionTrailer(impl_->gif) == GIF_ERROR)
    throw Error(path + ": " + gif_error(impl_->gif->Error));
  const std::size_t n = static_cast<std::size_t>(width) * height;
  impl_->r.resize(n);
  impl_->g.resize(n);
  impl_->b.resize(n);
  impl_->indices.resize(n);
}

GifWriter::~GifWriter() {
  if (impl_ && impl_->gif) {
    int error = 0;
    EGifCloseFile(impl_->gif, &error);
    std::error_code ec;
    std::filesystem::remove(impl_->tmp, ec);
  }
}

void GifWriter::add_frame(const Canvas& frame) {
  GIN_CHECK(impl_->gif != nullptr, "GifWriter: already closed");
  GIN_CHECK(frame.is_image() && frame.width() == width_ && frame.height() == height_,
            "GifWriter: frames must be image canvases of the GIF's size");
  cairo_surface_flush(frame.surface());
  const unsigned char* data = cairo_image_surface_get_data(frame.surface());
  const int stride = cairo_image_surface_get_stride(frame.surface());
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      std::uint32_t v;
      std::memcpy(&v, data + y * stride + 4 * x, 4);
      const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
      impl_->r[i] = (v >> 16) & 0xff;
      impl_->g[i] = (v >> 8) & 0xff;
      impl_->b[i] = v & 0xff;
    }
  int colours = 256;
  GifColorType palette[256];
  if (GifQuantizeBuffer(width_, height_, &colours, impl_->r.data(), impl_->g.data(),
                        impl_->b.data(), impl_->indices.data(), palette) == GIF_ERROR)
    throw Error(path_ + ": colour quantisation failed");
  ColorMapObject* map = GifMakeMapObject(256, palette);
  if (!map) throw Error(path_ + ": out of memory");
  GraphicsControlBlock gcb{};
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.UserInputFlag = false;
  gcb.DelayTime = delay_;
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType ext[4];
  const std::size_t len = EGifGCBToExtension(&gcb, ext);
  bool ok = EGifPutExtension(impl_->gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(len), ext) !=
                GIF_ERROR &&
            EGifPutImageDesc(impl_->gif, 0, 0, width_, height_, false, map) != GIF_ERROR;
  for (int y = 0; ok && y < height_; ++y)
    ok = EGifPutLine(impl_->gif, impl_->indices.data() + static_cast<std::size_t>(y) * width_,
                     width_) != GIF_ERROR;
  GifFreeMapObject(map);
  if (!ok) throw Error(path_ + ": " + gif_error(impl_->gif->Error));
  ++frames_;
}

void GifWriter::close() {
  GIN_CHECK(impl_->gif != nullptr, "GifWriter: already closed");
  GIN_CHECK(frames_ > 0, "GifWriter: a GIF needs at least one frame");
  int error = 0;
  const int rc = EGifCloseFile(impl_->gif, &error);
  impl_->gif = nullptr;
  if (rc == GIF_ERROR) throw Error(path_ + ": " + gif_error(error));
  rename_into_place(impl_->tmp, path_);
}

GifImage read_gif(const std::string& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  if (!gif) throw DataError(path + ": not a readable GIF: " + gif_error(error));
  if (DGifSlurp(gif) == GIF_ERROR) {
    const std::string message = gif_error(gif->Error);
    DGifCloseFile(gif, &error);
    throw DataError(path + ": not a readable GIF: " + message);
  }
  GifImage image;
  image.width = gif->SWidth;
  image.height = gif->SHeight;
  std::vector<std::uint32_t> canvas(static_cast<std::size_t>(image.width) * image.height, 0);
  for (int k = 0; k < gif->ImageCount; ++k) {
    const SavedImage& s = gif->SavedImages[k];
    GraphicsControlBlock gcb{};
    if (DGifSavedExtensionToGCB(gif, k, &gcb) == GIF_OK && k == 0)
      image.delay_centiseconds = gcb.DelayTime;
    const ColorMapObject* map = s.ImageDesc.ColorMap ? s.ImageDesc.ColorMap : gif->SColorMap;
    if (!map) continue;
    const auto& d = s.ImageDesc;
    for (int y = 0; y < d.Height; ++y)
      for (int x = 0; x < d.Width; ++x) {
        const int cx = d.Left + x, cy = d.Top + y;
        if (cx < 0 || cy < 0 || cx >= image.width || cy >= image.height) continue;
        const int index = s.RasterBits[static_cast<std::size_t>(y) * d.Width + x];
        if (index == gcb.TransparentColor || index >= map->ColorCount) continue;
        const GifColorType c = map->Colors[index];
        canvas[static_cast<std::size_t>(cy) * image.width + cx] =
            (static_cast<std::uint32_t>(c.Red) << 16) | (c.Green << 8) | c.Blue;
      }
    image.frames.push_back(canvas);
  }
  DGifCloseFile(gif, &error);
  return image;
}

}  // namespace gin::drawing
