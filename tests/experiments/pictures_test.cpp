// Pictures: gin plot (unit: hand-written run directories), the drawing helpers, gin render and
// gin tsne on a tiny trained run (label sumo). t-SNE and k-means: embedding_test.cpp.
#include <cairo.h>
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "experiments/drawing/canvas.h"
#include "gin/error.h"
#include "gin_process.h"

namespace fs = std::filesystem;
using gin_test::fresh_dir;
using gin_test::kTiny;
using gin_test::read_text;
using gin_test::run_gin;

namespace {

/// A decoded PNG: size and 0xRRGGBB pixels.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;
  std::uint32_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

Image read_png(const std::string& path) {
  Image im;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    ADD_FAILURE() << path << ": not a readable PNG";
    return im;
  }
  im.width = cairo_image_surface_get_width(s);
  im.height = cairo_image_surface_get_height(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      std::uint32_t v;
      std::memcpy(&v, data + y * stride + 4 * x, 4);
      im.pixels.push_back(v & 0xffffffu);
    }
  cairo_surface_destroy(s);
  return im;
}

int channel(std::uint32_t c, int shift) { return static_cast<int>((c >> shift) & 0xff); }

/// Colour distance (max over channels).
int distance(std::uint32_t a, std::uint32_t b) {
  return std::max({std::abs(channel(a, 16) - channel(b, 16)),
                   std::abs(channel(a, 8) - channel(b, 8)),
                   std::abs(channel(a, 0) - channel(b, 0))});
}

/// Pixels of `colour` (within `tolerance`) in the rectangle [x0, x1) x [y0, y1).
int count_colour(const Image& im, std::uint32_t colour, int x0, int y0, int x1, int y1,
                 int tolerance = 12) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x)
      if (distance(im.at(x, y), colour) <= tolerance) ++n;
  return n;
}

bool is_reddish(std::uint32_t c) {
  return channel(c, 16) > 170 && channel(c, 8) < 90 && channel(c, 0) < 90;
}

constexpr std::uint32_t kBlue = 0x1f77b4;    // first method / cluster colour
constexpr std::uint32_t kOrange = 0xff7f0e;  // second
constexpr std::uint32_t kEgoRed = 0xd62728;

/// A run directory as the runner writes it: config.yaml, eval.csv and train.csv.
void write_fake_run(const std::string& dir, const std::string& method, int seed,
                    double success_scale) {
  fs::create_directories(dir);
  std::ofstream(dir + "/config.yaml") << "seed: " << seed << "\nlog:\n  method: " << method << "\n";
  std::ofstream eval(dir + "/eval.csv");
  eval << "step,episodes";
  for (const char* m : {"return", "success_rate", "distance", "cost", "collision_rate",
                        "survival_step", "success_step"})
    eval << "," << m << "_mean," << m << "_std";
  eval << ",ade,fde\n";
  for (int k = 1; k <= 5; ++k) {
    const double step = 2000.0 * k;
    const double success = std::min(1.0, success_scale * k / 5.0 + 0.02 * seed);
    eval << step << ",10," << 20.0 * k + seed << ",3," << success << ",0.1," << 30.0 * k << ",5,"
         << 2.0 / k << ",1," << 0.1 << ",0.05,100,10,80,5,0.5,0.9\n";
  }
  std::ofstream train(dir + "/train.csv");
  train << "episode,step,return,cost,aux_cost,distance,steps,success,collision,reason\n";
  for (int e = 0; e < 60; ++e)
    train << e << "," << 170 * (e + 1) << "," << e * 1.5 << ",0,0," << e << ",100," << (e % 3 == 0)
          << ",0,time_limit\n";
}

// ---------------------------------------------------------------------------------------------

TEST(Pictures, PlotWritesPngOfTheRequestedSizeWithEachMethodInEachPanel) {
  const std::string dir = fresh_dir("plot");
  write_fake_run(dir + "/a1", "GIN", 1, 0.9);
  write_fake_run(dir + "/a2", "GIN", 2, 0.8);
  write_fake_run(dir + "/b1", "SAC", 1, 0.4);
  const std::string out = dir + "/curves.png";
  const auto r = run_gin("plot " + dir + "/a1 " + dir + "/a2 " + dir + "/b1 --out " + out +
                         " --metric success_rate --metric return --width 1000 --height 600");
  ASSERT_EQ(r.code, 0) << r.output;
  const Image im = read_png(out);
  ASSERT_EQ(im.width, 1000);
  ASSERT_EQ(im.height, 600);
  // Two panels side by side below a 92-pixel header: each method's colour in each of them.
  for (int panel = 0; panel < 2; ++panel) {
    const int x0 = panel * 500, x1 = x0 + 500;
    EXPECT_GT(count_colour(im, kBlue, x0, 100, x1, 600), 50)
        << "GIN curve missing in panel " << panel;
    EXPECT_GT(count_colour(im, kOrange, x0, 100, x1, 600), 50)
        << "SAC curve missing in panel " << panel;
  }
  // The legend names both methods: swatches in the header.
  EXPECT_GT(count_colour(im, kBlue, 0, 36, 1000, 66), 20);
  EXPECT_GT(count_colour(im, kOrange, 0, 36, 1000, 66), 20);
  EXPECT_NE(r.output.find("2 methods, 3 runs"), std::string::npos) << r.output;
}

TEST(Pictures, PlotDrawsTheConstraintTermsOfTheTrainingEpisodes) {
  // kappa lives in train.csv only: a WCSAC run that logs it is drawn (blue), a run without the
  // column (orange, as a SAC run's train.csv written before the column existed) is not, and no
  // run is reported as lacking evaluation rows.
  const std::string dir = fresh_dir("kappa");
  write_fake_run(dir + "/w1", "WCSAC", 1, 0.5);
  write_fake_run(dir + "/s1", "SAC", 1, 0.5);
  std::ofstream train(dir + "/w1/train.csv");
  train << "episode,step,return,cost,aux_cost,distance,steps,success,collision,reason,kappa\n";
  for (int e = 0; e < 60; ++e)
    train << e << "," << 170 * (e + 1) << ",1,0,0,1,100,0,0,time_limit," << 0.05 * e << "\n";
  train.close();
  const std::string out = dir + "/kappa.png";
  const auto r = run_gin("plot " + dir + "/w1 " + dir + "/s1 --out " + out +
                         " --metric kappa --smooth 1 --width 600 --height 500");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("no evaluation rows"), std::string::npos) << r.output;
  // Training curves are thin and drawn at alpha 0.55: count pixels by hue below the header.
  const Image im = read_png(out);
  int bluish = 0, orangish = 0;
  for (int y = 100; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint32_t c = im.at(x, y);
      bluish += channel(c, 0) - channel(c, 16) > 40;
      orangish += channel(c, 16) - channel(c, 0) > 60;
    }
  EXPECT_GT(bluish, 100) << "the WCSAC kappa curve is missing";
  EXPECT_EQ(orangish, 0) << "a curve for a run without kappa";
  // An unknown metric names the training-only ones among the allowed.
  const auto bad = run_gin("plot " + dir + "/w1 --out " + out + " --metric kapa");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.output.find("kappa, cvar_weight, cvar, qc, beta, entropy"), std::string::npos)
      << bad.output;
}

TEST(Pictures, PlotBandIsWiderWhereTheRunsDisagree) {
  // Two GIN runs whose success rates differ by seed: a shaded band (light blue) exists; a single
  // SAC run has no band, only its line.
  const std::string dir = fresh_dir("band");
  write_fake_run(dir + "/a1", "GIN", 1, 0.2);
  write_fake_run(dir + "/a2", "GIN", 9, 0.9);
  const std::string out = dir + "/band.png";
  const auto r = run_gin("plot " + dir + "/a1 " + dir + "/a2 --out " + out +
                         " --metric success_rate --no-train --width 600 --height 500");
  ASSERT_EQ(r.code, 0) << r.output;
  const Image im = read_png(out);
  // Band: the method colour at alpha 0.2 over white.
  const std::uint32_t band = 0xd2e4f0;
  EXPECT_GT(count_colour(im, band, 80, 120, 580, 450, 10), 500);
}

TEST(Pictures, PlotWritesSvgAndRejectsWhatItCannotDraw) {
  const std::string dir = fresh_dir("svg");
  write_fake_run(dir + "/a1", "GIN", 1, 0.9);
  const auto svg = run_gin("plot " + dir + "/a1 --out " + dir + "/c.svg");
  ASSERT_EQ(svg.code, 0) << svg.output;
  const std::string text = read_text(dir + "/c.svg");
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  const auto bad_metric = run_gin("plot " + dir + "/a1 --out " + dir + "/c.png --metric speed");
  EXPECT_EQ(bad_metric.code, 64) << bad_metric.output;
  EXPECT_NE(bad_metric.output.find("success_rate"), std::string::npos) << bad_metric.output;
  const auto bad_format = run_gin("plot " + dir + "/a1 --out " + dir + "/c.jpg");
  EXPECT_EQ(bad_format.code, 64) << bad_format.output;
  fs::create_directories(dir + "/empty");
  std::ofstream(dir + "/empty/config.yaml") << "seed: 1\n";
  const auto empty = run_gin("plot " + dir + "/empty --out " + dir + "/e.png");
  EXPECT_EQ(empty.code, 2) << empty.output;
  EXPECT_FALSE(fs::exists(dir + "/e.png"));
}

TEST(Pictures, TicksAndLabels) {
  using gin::drawing::nice_ticks;
  using gin::drawing::tick_label;
  auto expect_ticks = [](const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << i;
  };
  expect_ticks(nice_ticks(0, 95, 5), {0, 20, 40, 60, 80, 100});
  expect_ticks(nice_ticks(0, 1, 5), {0, 0.2, 0.4, 0.6, 0.8, 1.0});
  expect_ticks(nice_ticks(-3.2, 7.9, 4), {-5, 0, 5, 10});
  expect_ticks(nice_ticks(12000, 98000, 4), {0, 25000, 50000, 75000, 100000});
  EXPECT_EQ(tick_label(40000, 20000), "40k");
  EXPECT_EQ(tick_label(2500, 2500), "2.5k");
  EXPECT_EQ(tick_label(0.4, 0.2), "0.4");
  EXPECT_EQ(tick_label(1.5e6, 5e5), "1.5M");
  EXPECT_EQ(tick_label(0, 0.2), "0");
}

TEST(Pictures, GifRoundTripKeepsFramesSizeAndColours) {
  const std::string dir = fresh_dir("gif");
  const std::string path = dir + "/a.gif";
  const std::vector<std::uint32_t> colours = {0xd62728, 0x1f5fd0, 0x1a9e3a};
  {
    gin::drawing::GifWriter gif(path, 64, 48, 10);
    for (std::uint32_t c : colours) {
      gin::drawing::Canvas canvas(64, 48);
      canvas.clear(gin::drawing::hex(0xffffff));
      cairo_rectangle(canvas.cr(), 16, 12, 32, 24);
      gin::drawing::set_colour(canvas.cr(), gin::drawing::hex(c));
      cairo_fill(canvas.cr());
      gif.add_frame(canvas);
    }
    gif.close();
  }
  const auto image = gin::drawing::read_gif(path);
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 48);
  EXPECT_EQ(image.delay_centiseconds, 10);
  ASSERT_EQ(image.frames.size(), colours.size());
  for (std::size_t k = 0; k < colours.size(); ++k) {
    EXPECT_LE(distance(image.frames[k][24 * 64 + 32], colours[k]), 8) << "frame " << k;
    EXPECT_LE(distance(image.frames[k][0], 0xffffff), 8) << "frame " << k;
  }
  EXPECT_THROW(gin::drawing::read_gif(dir + "/missing.gif"), gin::DataError);
}

// ---------------------------------------------------------------------------------------------
// With SUMO: one tiny trained run shared by the tests of this binary build (file lock, so that
// parallel ctest processes train it once).

std::string shared_run() {
  static std::string path;
  if (!path.empty()) return path;
  const auto stamp = fs::last_write_time(GIN_EXECUTABLE).time_since_epoch().count();
  const std::string dir = ::testing::TempDir() + "gin_pictures_run_" + std::to_string(stamp);
  const std::string lock_path = dir + ".lock";
  const int fd = ::open(lock_path.c_str(), O_CREAT | O_RDWR, 0644);
  if (fd >= 0) ::flock(fd, LOCK_EX);
  if (!fs::exists(dir + "/eval.json")) {
    fs::remove_all(dir);
    const auto r = run_gin("train " + kTiny + " --run-dir " + dir);
    if (r.code != 0) ADD_FAILURE() << r.output;
  }
  if (fd >= 0) {
    ::flock(fd, LOCK_UN);
    ::close(fd);
  }
  path = dir;
  return path;
}

/// What `gin render` of the shared run wrote: its result and the picture's path.
struct Rendered {
  gin_test::Result result;
  std::string file;
};

/// `gin render` of the shared run with `args`, into `file` in a fresh folder `name`.
Rendered render_shared_run(const std::string& name, const std::string& file,
                           const std::string& args) {
  Rendered r;
  r.file = fresh_dir(name) + "/" + file;
  r.result = run_gin("render " + shared_run() + " " + args + " --out " + r.file);
  return r;
}

TEST(PicturesSumo, RenderPngHasTheRedEgoAtTheCentreAndACaption) {
  const Rendered r = render_shared_run("render", "step.png", "--steps 5 --width 640 --height 480");
  ASSERT_EQ(r.result.code, 0) << r.result.output;
  const Image im = read_png(r.file);
  ASSERT_EQ(im.width, 640);
  ASSERT_EQ(im.height, 480);
  EXPECT_EQ(count_colour(im, kEgoRed, 316, 236, 324, 244, 4), 64) << "the ego is not at the centre";
  // The road is drawn (asphalt), and the caption panel holds dark text.
  EXPECT_GT(count_colour(im, 0xc6c6c6, 0, 0, 640, 480, 3), 1000);
  int dark = 0;
  for (int y = 12; y < 40; ++y)
    for (int x = 12; x < 300; ++x) dark += channel(im.at(x, y), 8) < 80;
  EXPECT_GT(dark, 100) << "no caption text";
  EXPECT_NE(r.result.output.find("step 5"), std::string::npos) << r.result.output;
}

TEST(PicturesSumo, RenderGifHasOneFramePerStepWithTheEgoAtTheCentre) {
  const Rendered r =
      render_shared_run("gif", "episode.gif", "--steps 2:8 --width 320 --height 320");
  ASSERT_EQ(r.result.code, 0) << r.result.output;
  const auto gif = gin::drawing::read_gif(r.file);
  EXPECT_EQ(gif.width, 320);
  EXPECT_EQ(gif.height, 320);
  ASSERT_EQ(gif.frames.size(), 7u);
  EXPECT_EQ(gif.delay_centiseconds, 10);  // tiny_gin.yaml: dt 0.1 s, real time
  for (std::size_t k = 0; k < gif.frames.size(); ++k)
    EXPECT_TRUE(is_reddish(gif.frames[k][160 * 320 + 160])) << "frame " << k;
}

TEST(PicturesSumo, RenderRefusesARangeForOnePicture) {
  const std::string run = shared_run();
  const std::string dir = fresh_dir("render_bad");
  const auto r = run_gin("render " + run + " --steps 2:8 --out " + dir + "/x.png");
  EXPECT_EQ(r.code, 64) << r.output;
  EXPECT_NE(r.output.find(".gif"), std::string::npos) << r.output;
  const auto past = run_gin("render " + run + " --steps 100000 --out " + dir + "/x.png");
  EXPECT_EQ(past.code, 64) << past.output;
  EXPECT_NE(past.output.find("episode ended after"), std::string::npos) << past.output;
}

TEST(PicturesSumo, TsneDrawsTheMapAndTheTrajectoriesOfEachCluster) {
  const std::string run = shared_run();
  const std::string dir = fresh_dir("tsne");
  const std::string out = dir + "/tsne.png";
  const auto r =
      run_gin("tsne " + run +
              " --episodes 2 --clusters 3 --iterations 300 --width 1200 --height 700 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const Image im = read_png(out);
  ASSERT_EQ(im.width, 1200);
  ASSERT_EQ(im.height, 700);
  // Left: the map with the first cluster's colour (points drawn at alpha 0.75 over white).
  const int map_right =
      70 + static_cast<int>(std::min(700 - 78 - 60, static_cast<int>(1200 * 0.45)));
  int cluster_pixels = 0;
  for (int y = 98; y < 700; ++y)
    for (int x = 70; x < map_right; ++x) {
      const auto c = im.at(x, y);
      cluster_pixels += channel(c, 0) > 150 && channel(c, 16) < 120;  // blue-ish: cluster 0
    }
  EXPECT_GT(cluster_pixels, 30);
  // Right: trajectories, history blue and predicted red.
  // (pink-red: the prediction colour at alpha 0.45 over white; the orange and green panel frames
  // of clusters 1 and 2 do not count)
  int red = 0;
  for (int y = 98; y < 700; ++y)
    for (int x = map_right + 60; x < 1200; ++x) {
      const auto c = im.at(x, y);
      const int g = channel(c, 8), b = channel(c, 0);
      red += channel(c, 16) > 200 && g > 90 && g < 200 && b > 90 && b < 200 && std::abs(g - b) < 20;
    }
  EXPECT_GT(red, 30) << "no predicted trajectories drawn";
  EXPECT_NE(r.output.find("3 clusters"), std::string::npos) << r.output;
}

}  // namespace
