// A saved semantic map or a simulated world seen from above, as a PNG with a legend:
//
//   rosrun roam render_topdown --map FILE.ot --classes config/classes_office.yaml --out map.png
//   rosrun roam render_topdown --world office|village|FILE.bt [--world-seed N] [--world-size M]
//                              --classes config/classes_office.yaml --out truth.png
//
// Pixels: the palette colour of the highest occupied voxel at most --max-height high,
// grey = unknown, white = observed free (semantic_octomap/top_down_class_image.h);
// north up (x right, y up). Exit status 0, 1 on a failure (message on stderr), 2 on a
// usage error.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "roam_sim/world_loader.h"
#include "roam_sim/world_top_down.h"
#include "semantic_octomap/class_palette_file.h"
#include "semantic_octomap/top_down_class_image.h"

namespace {

const char* const kUsage =
    "usage: render_topdown (--map FILE.ot | --world office|village|FILE.bt|FILE.ot [--world-seed N]\n"
    "                       [--world-size M] [--door-width M] [--world-resolution M] [--class-rules FILE])\n"
    "                      --classes PALETTE.yaml --out FILE.png [--pixel M] [--max-height M]\n"
    "                      [--region XMIN,YMIN,XMAX,YMAX] [--scale K] [--no-legend]\n"
    "  --world-*, --door-width  the simulator's world parameters (world_loader.h; defaults: seed 0, size 30 m\n"
    "                   office / 100 m village, doors 0.9 m; scripts/explore and scripts/team use\n"
    "                   --world-size 12 --door-width 2.0 for the office)\n"
    "  --pixel M        pixel edge [m] (default: the map's / world's voxel edge)\n"
    "  --max-height M   ignore voxels whose centre is higher [m] (default 2.0; the office ceiling)\n"
    "  --region ...     the area drawn [m] (default: the map's known leaves / the world's box);\n"
    "                   give the same to a map and its world to compare them pixel by pixel\n"
    "  --scale K        draw each pixel as K x K (default 1)\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Arguments {
  std::string map, world, classes, out;
  roam::sim::WorldSpec spec;
  roam::TopDownOptions options;
  int scale = 1;
  bool legend = true;
  bool door_width_set = false;
};

double number(const std::string& flag, const std::string& text) {
  std::istringstream in(text);
  double value;
  if (!(in >> value) || !in.eof() || !std::isfinite(value)) throw UsageError(flag + ": not a number: '" + text + "'");
  return value;
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "-h" || flag == "--help") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (flag == "--no-legend") {
      a.legend = false;
      continue;
    }
    if (i + 1 >= argc) throw UsageError(flag == "" ? "empty argument" : flag + ": missing value (or unknown flag)");
    const std::string value = argv[++i];
    if (flag == "--map") {
      a.map = value;
    } else if (flag == "--world") {
      a.world = value;
    } else if (flag == "--classes") {
      a.classes = value;
    } else if (flag == "--out") {
      a.out = value;
    } else if (flag == "--world-seed") {
      const double seed = number(flag, value);
      if (seed < 0 || seed > 4294967295.0 || seed != std::floor(seed)) throw UsageError(flag + ": expected 0..2^32-1");
      a.spec.seed = static_cast<uint32_t>(seed);
    } else if (flag == "--world-size") {
      a.spec.size = number(flag, value);
    } else if (flag == "--door-width") {
      a.spec.door_width = number(flag, value);
      a.door_width_set = true;
    } else if (flag == "--world-resolution") {
      a.spec.resolution = number(flag, value);
    } else if (flag == "--class-rules") {
      a.spec.class_rules = value;
    } else if (flag == "--pixel") {
      a.options.pixel = number(flag, value);
      if (!(a.options.pixel > 0)) throw UsageError("--pixel must be > 0");
    } else if (flag == "--max-height") {
      a.options.max_height = number(flag, value);
    } else if (flag == "--region") {
      double v[4];
      std::istringstream in(value);
      std::string part;
      for (int k = 0; k < 4; ++k) {
        if (!std::getline(in, part, ',')) throw UsageError("--region: expected XMIN,YMIN,XMAX,YMAX");
        v[k] = number(flag, part);
      }
      if (std::getline(in, part)) throw UsageError("--region: expected XMIN,YMIN,XMAX,YMAX");
      a.options.min_x = v[0];
      a.options.min_y = v[1];
      a.options.max_x = v[2];
      a.options.max_y = v[3];
    } else if (flag == "--scale") {
      const double s = number(flag, value);
      if (s < 1 || s > 64 || s != std::floor(s)) throw UsageError("--scale: expected an integer 1..64");
      a.scale = static_cast<int>(s);
    } else {
      throw UsageError("unknown argument '" + flag + "'");
    }
  }
  if (a.map.empty() == a.world.empty()) throw UsageError("give exactly one of --map and --world");
  if (a.classes.empty()) throw UsageError("--classes is required");
  if (a.out.empty()) throw UsageError("--out is required");
  if (!a.map.empty() && (a.spec.seed || a.spec.size || a.spec.resolution || a.door_width_set ||
                         !a.spec.class_rules.empty()))
    throw UsageError("--world-*, --door-width and --class-rules go with --world, not --map");
  try {
    a.options.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  a.spec.world = a.world;
  return a;
}

cv::Scalar bgr(const roam::Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }

/// The image (scaled) above a legend strip: a swatch and the name of every class of the
/// palette, then unknown and free, wrapped to the image's width (at least 240 px).
cv::Mat compose(const roam::TopDownClassImage& image, const roam::ClassPalette& palette, int scale, bool legend) {
  const std::vector<roam::Rgb> rgb = image.colours(palette);
  cv::Mat pixels(image.height(), image.width(), CV_8UC3);
  for (int r = 0; r < image.height(); ++r)
    for (int c = 0; c < image.width(); ++c) {
      const roam::Rgb& p = rgb[static_cast<size_t>(r) * image.width() + c];
      pixels.at<cv::Vec3b>(r, c) = cv::Vec3b(p.b, p.g, p.r);
    }
  if (scale > 1) cv::resize(pixels, pixels, cv::Size(), scale, scale, cv::INTER_NEAREST);
  if (!legend) return pixels;

  std::vector<std::pair<std::string, roam::Rgb>> entries;
  for (const roam::SemanticClass& c : palette.classes()) entries.emplace_back(c.name, c.colour);
  entries.emplace_back("unknown", roam::kTopDownUnknownColour);
  entries.emplace_back("free", roam::kTopDownFreeColour);
  const int font = cv::FONT_HERSHEY_SIMPLEX, swatch = 12, pad = 6, line = 20;
  const double font_scale = 0.4;
  const int width = std::max(pixels.cols, 240);
  // Lay out the entries once to know the strip's height.
  std::vector<cv::Point> at;
  int x = pad, y = pad;
  for (const auto& e : entries) {
    int baseline = 0;
    const int w = swatch + 4 + cv::getTextSize(e.first, font, font_scale, 1, &baseline).width + 2 * pad;
    if (x + w > width && x > pad) {
      x = pad;
      y += line;
    }
    at.emplace_back(x, y);
    x += w;
  }
  const int strip = y + line + pad / 2;
  cv::Mat out(pixels.rows + strip, width, CV_8UC3, cv::Scalar(0, 0, 0));
  pixels.copyTo(out(cv::Rect((width - pixels.cols) / 2, 0, pixels.cols, pixels.rows)));
  out(cv::Rect(0, pixels.rows, width, strip)).setTo(cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < entries.size(); ++i) {
    const cv::Point p(at[i].x, pixels.rows + at[i].y);
    cv::rectangle(out, cv::Rect(p.x, p.y, swatch, swatch), bgr(entries[i].second), cv::FILLED);
    cv::rectangle(out, cv::Rect(p.x, p.y, swatch, swatch), cv::Scalar(0, 0, 0), 1);
    cv::putText(out, entries[i].first, cv::Point(p.x + swatch + 4, p.y + swatch - 1), font, font_scale,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  try {
    args = parse(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "render_topdown: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    const roam::ClassPalette palette = roam::readClassPaletteFile(args.classes);
    std::string source;
    roam::TopDownClassImage image = [&]() {
      if (!args.map.empty()) {
        source = "map " + args.map;
        return roam::renderMapFileTopDown(args.map, palette, args.options);
      }
      roam::sim::LoadedWorld loaded = roam::sim::loadWorld(args.spec);
      source = "world " + loaded.description;
      if (args.world == "office") source += ", doors " + std::to_string(args.spec.door_width).substr(0, 4) + " m";
      return roam::sim::renderTopDown(loaded.world, args.options);
    }();
    cv::Mat out;
    try {
      out = compose(image, palette, args.scale, args.legend);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(source + ": " + e.what() + " " + args.classes + " (another world's palette?)");
    }
    bool written = false;
    try {
      written = cv::imwrite(args.out, out);
    } catch (const cv::Exception& e) {
      throw std::runtime_error("cannot write " + args.out + ": " + e.what());
    }
    if (!written) throw std::runtime_error("cannot write " + args.out + " (directory missing? extension not .png?)");
    const std::vector<size_t> counts = image.stateCounts();
    std::printf("render_topdown: %s -> %s: %d x %d pixels of %.3f m from (%.3f, %.3f); %zu occupied, %zu free, %zu "
                "unknown\n",
                source.c_str(), args.out.c_str(), image.width(), image.height(), image.pixel(), image.minX(),
                image.minY(), counts[2], counts[1], counts[0]);
  } catch (const std::exception& e) {
    std::cerr << "render_topdown: ERROR: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
