#include "semantic_octomap/top_down_class_image.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <stdexcept>

namespace roam {

namespace {

// Region limits are rounded outwards to whole pixels with this slack, so that a limit
// on a voxel boundary (a multiple of the resolution) does not add a pixel by rounding.
constexpr double kSlack = 1e-6;

/// Pixel indices [first, last] whose centres first + (i + 0.5) * pixel lie in [a, b) along
/// one axis, or the one holding (a + b) / 2 when none does; false when outside [0, n).
bool pixelRange(double a, double b, double origin, double pixel, int n, int& first, int& last) {
  const double u0 = (a - origin) / pixel - 0.5, u1 = (b - origin) / pixel - 0.5;
  long lo = static_cast<long>(std::ceil(u0)), hi = static_cast<long>(std::ceil(u1)) - 1;
  if (hi < lo) lo = hi = static_cast<long>(std::floor(((a + b) / 2 - origin) / pixel));
  lo = std::max(lo, 0L);
  hi = std::min(hi, static_cast<long>(n) - 1);
  if (hi < lo) return false;
  first = static_cast<int>(lo);
  last = static_cast<int>(hi);
  return true;
}

}  // namespace

bool TopDownOptions::hasRegion() const {
  return !std::isnan(min_x) || !std::isnan(min_y) || !std::isnan(max_x) || !std::isnan(max_y);
}

void TopDownOptions::validate() const {
  if (!(pixel >= 0.0) || !std::isfinite(pixel)) throw std::invalid_argument("top-down image: pixel must be >= 0 m");
  if (std::isnan(max_height)) throw std::invalid_argument("top-down image: max_height is NaN");
  if (!hasRegion()) return;
  if (!std::isfinite(min_x) || !std::isfinite(min_y) || !std::isfinite(max_x) || !std::isfinite(max_y))
    throw std::invalid_argument("top-down image: the region needs all four finite limits min_x, min_y, max_x, max_y");
  if (!(min_x < max_x) || !(min_y < max_y))
    throw std::invalid_argument("top-down image: the region must have min_x < max_x and min_y < max_y");
}

TopDownClassImage::TopDownClassImage(double min_x, double min_y, int width, int height, double pixel)
    : min_x_(min_x), min_y_(min_y), width_(width), height_(height), pixel_(pixel) {
  if (!(pixel > 0.0) || !std::isfinite(pixel)) throw std::invalid_argument("TopDownClassImage: pixel must be > 0");
  if (width <= 0 || height <= 0) throw std::invalid_argument("TopDownClassImage: empty image");
  if (static_cast<double>(width) * height > 1e8)
    throw std::invalid_argument("TopDownClassImage: " + std::to_string(width) + " x " + std::to_string(height) +
                                " pixels is too large (choose a larger pixel or a smaller region)");
  cells_.resize(static_cast<size_t>(width) * height);
}

TopDownClassImage TopDownClassImage::covering(double min_x, double min_y, double max_x, double max_y, double pixel) {
  if (!(pixel > 0.0)) throw std::invalid_argument("TopDownClassImage: pixel must be > 0");
  const double w = std::ceil((max_x - min_x) / pixel - kSlack), h = std::ceil((max_y - min_y) / pixel - kSlack);
  if (!(w < 1e8 && h < 1e8)) throw std::invalid_argument("TopDownClassImage: region too large for the pixel size");
  return TopDownClassImage(min_x, min_y, std::max(1, static_cast<int>(w)), std::max(1, static_cast<int>(h)), pixel);
}

template <typename F>
void TopDownClassImage::forPixels(double x0, double y0, double x1, double y1, F&& f) {
  int c0, c1, j0, j1;  // j counts rows from the bottom (y up)
  if (!pixelRange(x0, x1, min_x_, pixel_, width_, c0, c1) || !pixelRange(y0, y1, min_y_, pixel_, height_, j0, j1))
    return;
  for (int j = j0; j <= j1; ++j) {
    TopDownCell* row = &cells_[static_cast<size_t>(height_ - 1 - j) * width_];
    for (int c = c0; c <= c1; ++c) f(row[c]);
  }
}

void TopDownClassImage::markOccupied(double x0, double y0, double x1, double y1, double z, uint16_t class_id) {
  forPixels(x0, y0, x1, y1, [&](TopDownCell& cell) {
    if (cell.state == TopDownCell::State::kOccupied && cell.top_z >= z) return;
    cell.state = TopDownCell::State::kOccupied;
    cell.class_id = class_id;
    cell.top_z = z;
  });
}

void TopDownClassImage::markFree(double x0, double y0, double x1, double y1) {
  forPixels(x0, y0, x1, y1, [](TopDownCell& cell) {
    if (cell.state == TopDownCell::State::kUnknown) cell.state = TopDownCell::State::kFree;
  });
}

std::vector<size_t> TopDownClassImage::stateCounts() const {
  std::vector<size_t> counts(3, 0);
  for (const TopDownCell& cell : cells_) ++counts[static_cast<int>(cell.state)];
  return counts;
}

std::vector<Rgb> TopDownClassImage::colours(const ClassPalette& palette) const {
  std::vector<Rgb> out(cells_.size());
  for (size_t i = 0; i < cells_.size(); ++i) {
    const TopDownCell& cell = cells_[i];
    switch (cell.state) {
      case TopDownCell::State::kUnknown:
        out[i] = kTopDownUnknownColour;
        break;
      case TopDownCell::State::kFree:
        out[i] = kTopDownFreeColour;
        break;
      case TopDownCell::State::kOccupied: {
        const int index = palette.indexOf(cell.class_id);
        if (index < 0)
          throw std::invalid_argument("top-down image: class id " + std::to_string(cell.class_id) +
                                      " is not in the palette");
        out[i] = palette.at(index).colour;
        break;
      }
    }
  }
  return out;
}

TopDownClassImage renderTopDown(const SemanticOcTree& map, const TopDownOptions& options) {
  options.validate();
  const double pixel = options.pixel > 0.0 ? options.pixel : map.getResolution();
  double min_x = options.min_x, min_y = options.min_y, max_x = options.max_x, max_y = options.max_y;
  if (!options.hasRegion()) {
    if (map.getNumLeafNodes() == 0) throw std::invalid_argument("top-down image: the map is empty");
    min_x = min_y = std::numeric_limits<double>::infinity();
    max_x = max_y = -std::numeric_limits<double>::infinity();
    for (auto it = map.begin_leafs(); it != map.end_leafs(); ++it) {
      const double half = it.getSize() / 2;
      min_x = std::min(min_x, it.getX() - half);
      max_x = std::max(max_x, it.getX() + half);
      min_y = std::min(min_y, it.getY() - half);
      max_y = std::max(max_y, it.getY() + half);
    }
  }
  TopDownClassImage image = TopDownClassImage::covering(min_x, min_y, max_x, max_y, pixel);
  for (auto it = map.begin_leafs(); it != map.end_leafs(); ++it) {
    const double half = it.getSize() / 2, x = it.getX(), y = it.getY(), z = it.getZ();
    const uint16_t class_id = it->semantics().mostLikelyClass();
    if (map.isNodeOccupied(*it) && class_id != kFreeClassId) {
      if (z <= options.max_height) image.markOccupied(x - half, y - half, x + half, y + half, z, class_id);
    } else if (z - half <= options.max_height) {
      image.markFree(x - half, y - half, x + half, y + half);
    }
  }
  return image;
}

TopDownClassImage renderMapFileTopDown(const std::string& path, const ClassPalette& palette,
                                       const TopDownOptions& options) {
  std::unique_ptr<SemanticOcTree> map;
  try {
    map = SemanticOcTree::readFile(path);
  } catch (const std::exception& e) {
    throw std::runtime_error("map file " + path + ": " + e.what());
  }
  for (const SemanticClass& c : map->palette().classes()) {
    const int index = palette.indexOf(c.id);
    if (index < 0)
      throw std::runtime_error("map file " + path + ": class " + std::to_string(c.id) + " (" + c.name +
                               ") is not in the given palette");
    if (palette.at(index).name != c.name)
      throw std::runtime_error("map file " + path + ": class " + std::to_string(c.id) + " is " + c.name +
                               " in the map but " + palette.at(index).name + " in the given palette");
  }
  try {
    return renderTopDown(*map, options);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("map file " + path + ": " + e.what());
  }
}

}  // namespace roam
