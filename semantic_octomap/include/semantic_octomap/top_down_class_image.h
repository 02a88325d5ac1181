#ifndef SEMANTIC_OCTOMAP_TOP_DOWN_CLASS_IMAGE_H
#define SEMANTIC_OCTOMAP_TOP_DOWN_CLASS_IMAGE_H

// A semantic map seen from above: per ground cell (x, y) the class of the highest
// occupied voxel, for the demo report's pictures of a robot's map beside the simulated
// world (roam_sim/world_top_down.h renders the world the same way; the program is
// rosrun roam render_topdown, roam_sim/tools/render_topdown.cpp).

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "semantic_octomap/class_palette.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// What is seen from above in one cell.
struct TopDownCell {
  enum class State : uint8_t { kUnknown, kFree, kOccupied };
  State state = State::kUnknown;
  uint16_t class_id = kFreeClassId;  ///< kOccupied: class of the highest occupied voxel
  double top_z = -std::numeric_limits<double>::infinity();  ///< kOccupied: its centre z [m]
};

/// Display colours of the cells that show no class (the classes take the palette's).
constexpr Rgb kTopDownUnknownColour{128, 128, 128};  ///< never observed
constexpr Rgb kTopDownFreeColour{255, 255, 255};     ///< observed, no occupied voxel

/// The region and scale of a top-down image.
struct TopDownOptions {
  /// [m] edge of one pixel; 0: the source's voxel edge (one pixel per column).
  double pixel = 0.0;
  /// [m] voxels whose centre lies higher are left out: the office's ceiling (from 2.8 m)
  /// would otherwise hide every room. +inf keeps everything.
  double max_height = 2.0;
  /// [m] the region [min_x, max_x] x [min_y, max_y]; all four NaN: the source's bounds
  /// (a map's known leaves, a world's box), so that two images of one place can be
  /// given the same region and compared pixel by pixel.
  double min_x = std::numeric_limits<double>::quiet_NaN();
  double min_y = std::numeric_limits<double>::quiet_NaN();
  double max_x = std::numeric_limits<double>::quiet_NaN();
  double max_y = std::numeric_limits<double>::quiet_NaN();

  bool hasRegion() const;
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// A grid of TopDownCell over a rectangle, north up: pixel (col, row) with row 0 at the
/// top covers x in min_x + pixel * [col, col + 1) and y in max_y - pixel * [row + 1, row).
class TopDownClassImage {
 public:
  /// width x height pixels of edge `pixel` [m] from the corner (min_x, min_y).
  TopDownClassImage(double min_x, double min_y, int width, int height, double pixel);
  /// The pixels covering [min_x, max_x] x [min_y, max_y] (rounded outwards).
  static TopDownClassImage covering(double min_x, double min_y, double max_x, double max_y, double pixel);

  int width() const { return width_; }
  int height() const { return height_; }
  double pixel() const { return pixel_; }
  double minX() const { return min_x_; }
  double minY() const { return min_y_; }
  const TopDownCell& at(int col, int row) const { return cells_[static_cast<size_t>(row) * width_ + col]; }

  /// A source column with footprint [x0, x1) x [y0, y1) reaches the pixels whose centre
  /// lies in it or, when it holds no pixel centre (pixels larger than voxels), the
  /// pixel holding its centre; the highest occupied voxel of a pixel wins.
  void markOccupied(double x0, double y0, double x1, double y1, double z, uint16_t class_id);
  /// The pixels reached are known; they stay free unless a voxel marks them occupied.
  void markFree(double x0, double y0, double x1, double y1);

  /// Cells per state: {unknown, free, occupied}.
  std::vector<size_t> stateCounts() const;
  /// Row-major RGB pixels (row 0 at the top). Throws std::invalid_argument naming a
  /// class id that `palette` lacks.
  std::vector<Rgb> colours(const ClassPalette& palette) const;

 private:
  template <typename F>
  void forPixels(double x0, double y0, double x1, double y1, F&& f);

  double min_x_, min_y_;
  int width_, height_;
  double pixel_;
  std::vector<TopDownCell> cells_;
};

/// The top view of a semantic map: a leaf counts as occupied when isNodeOccupied and its
/// most likely class is not free (as evaluateMap predicts classes); an occupied leaf
/// whose centre is above options.max_height is ignored, and any other known leaf
/// reaching below it marks its columns known. Throws std::invalid_argument for bad
/// options or an empty map without options' region.
TopDownClassImage renderTopDown(const SemanticOcTree& map, const TopDownOptions& options);

/// Reads a map file (.ot of a SemanticOcTree) whose classes must be those of `palette`
/// (same id and name; the map may use fewer), and renders it. Throws std::runtime_error
/// naming the file for a missing, corrupt or other-class file.
TopDownClassImage renderMapFileTopDown(const std::string& path, const ClassPalette& palette,
                                       const TopDownOptions& options);

}  // namespace roam

#endif
