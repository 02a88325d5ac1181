#include "roam_sim/world_top_down.h"

#include <algorithm>
#include <cmath>

namespace roam {
namespace sim {

TopDownClassImage renderTopDown(const VoxelWorld& world, const TopDownOptions& options) {
  options.validate();
  const double res = world.resolution();
  const Eigen::Vector3d lo = world.minCorner(), hi = world.maxCorner();
  TopDownClassImage image =
      options.hasRegion()
          ? TopDownClassImage::covering(options.min_x, options.min_y, options.max_x, options.max_y,
                                        options.pixel > 0.0 ? options.pixel : res)
          : TopDownClassImage::covering(lo.x(), lo.y(), hi.x(), hi.y(), options.pixel > 0.0 ? options.pixel : res);
  const Eigen::Vector3i n = world.size();
  // Highest layer whose centre lo.z + (k + 0.5) res is at most max_height.
  const double top = std::floor((options.max_height - lo.z()) / res - 0.5 + 1e-9);
  const int k_top = static_cast<int>(std::min<double>(n.z() - 1, top));
  // Only the columns inside the image's region.
  const auto columns = [res](double a, double b, double origin, int count, int& first, int& last) {
    first = std::max(0, static_cast<int>(std::floor((a - origin) / res)));
    last = std::min(count - 1, static_cast<int>(std::ceil((b - origin) / res)));
  };
  int i0, i1, j0, j1;
  columns(image.minX(), image.minX() + image.width() * image.pixel(), lo.x(), n.x(), i0, i1);
  columns(image.minY(), image.minY() + image.height() * image.pixel(), lo.y(), n.y(), j0, j1);
  for (int j = j0; j <= j1; ++j) {
    const double y0 = lo.y() + j * res;
    for (int i = i0; i <= i1; ++i) {
      const double x0 = lo.x() + i * res;
      int k = k_top;
      uint16_t class_id = 0;
      for (; k >= 0; --k)
        if ((class_id = world.classAtIndex(Eigen::Vector3i(i, j, k))) != 0) break;
      if (class_id != 0)
        image.markOccupied(x0, y0, x0 + res, y0 + res, lo.z() + (k + 0.5) * res, class_id);
      else
        image.markFree(x0, y0, x0 + res, y0 + res);
    }
  }
  return image;
}

}  // namespace sim
}  // namespace roam
