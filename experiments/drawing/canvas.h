#pragma once
/// Drawing helpers shared by `gin plot`, `gin render` and `gin tsne`: a cairo canvas that
/// writes PNG or SVG, colours, text, chart axes with 1-2-5 ticks, and an animated GIF writer
/// (giflib). Coordinates are pixels, origin top-left, y down.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace gin::drawing {

enum class ImageFormat { kPng, kSvg, kGif };

/// The format of an output file from its extension (.png, .svg, .gif, any case). Throws
/// gin::UsageError naming the formats in `allowed` for any other extension.
ImageFormat image_format(const std::string& path, const std::vector<ImageFormat>& allowed);

/// A colour, components in [0, 1].
struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
};
/// 0xRRGGBB -> Rgb.
Rgb hex(std::uint32_t rgb);
/// Categorical colours for methods and clusters (Tableau 10), `index` modulo 10.
Rgb category_colour(int index);

/// A drawing surface. Image canvases are ARGB32 in memory (PNG files, GIF frames); SVG canvases
/// stream into a temporary file beside their path. save() puts the file in place (temp file then
/// rename, so a reader never sees half a picture).
class Canvas {
 public:
  /// An in-memory image of width x height pixels.
  Canvas(int width, int height);
  /// A canvas for `path`: SVG when it ends in .svg, else an image written as PNG by save().
  static Canvas for_file(const std::string& path, int width, int height);
  ~Canvas();
  Canvas(Canvas&& other) noexcept;
  Canvas& operator=(Canvas&& other) noexcept;
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_; }
  cairo_surface_t* surface() const { return surface_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool is_image() const { return svg_path_.empty(); }

  /// Paints the whole canvas.
  void clear(Rgb colour);
  /// Writes the picture to `path` (PNG for image canvases, the SVG document otherwise).
  /// Throws gin::Error when cairo or the file system fails.
  void save(const std::string& path);
  /// 0xRRGGBB of an image canvas pixel (alpha dropped); throws for SVG canvases.
  std::uint32_t pixel(int x, int y) const;

 private:
  Canvas() = default;
  void release();
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  int width_ = 0, height_ = 0;
  std::string svg_path_;  ///< temp file of an SVG canvas
};

enum class Align { kLeft, kCenter, kRight };

/// Text style: size in pixels, bold, colour.
struct TextStyle {
  double size = 14.0;
  bool bold = false;
  Rgb colour{0.1, 0.1, 0.1};
};

/// Draws `text` with its vertical middle at y, aligned at x; `angle` rad (counter-clockwise
/// from +x on screen, e.g. pi/2 for a y-axis label reading upwards).
void draw_text(cairo_t* cr, double x, double y, const std::string& text, const TextStyle& style,
               Align align = Align::kLeft, double angle = 0.0);
/// Width in pixels of `text` in `style`.
double text_width(cairo_t* cr, const std::string& text, const TextStyle& style);

void set_colour(cairo_t* cr, Rgb colour, double alpha = 1.0);

/// About `target` tick values at 1-2-5 steps covering [lo, hi] (the ends rounded outwards).
std::vector<double> nice_ticks(double lo, double hi, int target);
/// Tick label: "0", "2.5", "40k", "1.2M" (steps), at the precision the tick step needs.
std::string tick_label(double value, double step);

/// A chart's data-to-pixel mapping: pixel rectangle (x, y, w, h) and data ranges.
struct ChartArea {
  double x = 0, y = 0, w = 0, h = 0;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  double px(double v) const { return x + (v - x_lo) / (x_hi - x_lo) * w; }
  double py(double v) const { return y + h - (v - y_lo) / (y_hi - y_lo) * h; }
};

/// Frame, grid lines, tick labels, axis labels and title of a chart (ticks from the area's
/// ranges). Returns nothing; draws under the data (call first).
void draw_axes(cairo_t* cr, const ChartArea& area, const std::vector<double>& x_ticks,
               const std::vector<double>& y_ticks, const std::string& x_label,
               const std::string& y_label, const std::string& title);

/// Writes an animated GIF frame by frame (giflib; each frame gets its own 256-colour palette by
/// giflib's median-cut quantiser). The file appears at `path` on close().
class GifWriter {
 public:
  /// `delay_centiseconds` per frame; the animation loops forever.
  GifWriter(const std::string& path, int width, int height, int delay_centiseconds);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  /// Appends an image canvas of the writer's size. Throws gin::Error otherwise.
  void add_frame(const Canvas& frame);
  /// Finishes the file and renames it into place. Throws gin::Error when giflib fails.
  void close();
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  int width_, height_, delay_;
  int frames_ = 0;
};

/// A decoded GIF (checks and tests): every frame as 0xRRGGBB pixels, row-major.
struct GifImage {
  int width = 0, height = 0;
  int delay_centiseconds = 0;  ///< of the first frame
  std::vector<std::vector<std::uint32_t>> frames;
};
/// Reads a GIF file. Throws gin::DataError when it is not a readable GIF.
GifImage read_gif(const std::string& path);

}  // namespace gin::drawing
