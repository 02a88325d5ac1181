#include "ssmi_planner/planar_semantic_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace roam {
namespace {

double logFree(double occupancy_log_odds) { return -std::log1p(std::exp(occupancy_log_odds)); }

}  // namespace

PlanarRay PlanarRay::cast(double angle, double range_cells) {
  PlanarRay ray;
  const double d[2] = {std::cos(angle), std::sin(angle)};
  int cell[2] = {0, 0}, step[2];
  double t_max[2], t_delta[2];
  for (int a = 0; a < 2; ++a) {
    step[a] = d[a] > 0 ? 1 : -1;
    // From the cell centre the next border is half a cell away on either side.
    t_delta[a] = std::fabs(d[a]) > 1e-12 ? 1.0 / std::fabs(d[a]) : std::numeric_limits<double>::infinity();
    t_max[a] = 0.5 * t_delta[a];
  }
  while (true) {
    ray.offsets.emplace_back(cell[0], cell[1]);
    const int a = t_max[0] < t_max[1] ? 0 : 1;
    if (t_max[a] > range_cells) break;
    cell[a] += step[a];
    t_max[a] += t_delta[a];
  }
  return ray;
}

PlanarSemanticMap::PlanarSemanticMap(const SemanticOcTree& tree, const OccupancyGrid2D& grid,
                                     const GridProjectionOptions& band)
    : width_(grid.width),
      height_(grid.height),
      prior_(&tree.prior()),
      prior_log_free_(logFree(tree.prior().occupancyLogOdds())),
      cells_(static_cast<size_t>(grid.width) * grid.height, &tree.prior()),
      log_free_(cells_.size(), static_cast<float>(prior_log_free_)) {
  std::vector<float> occupancy(cells_.size(), -std::numeric_limits<float>::infinity());
  std::vector<uint8_t> known(cells_.size(), 0);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double half = it.getSize() / 2.0;
    if (it.getZ() + half <= band.min_z || it.getZ() - half >= band.max_z) continue;
    const bool ground = tree.isNodeOccupied(*it) &&
                        std::find(band.traversable_classes.begin(), band.traversable_classes.end(),
                                  it->semantics().mostLikelyClass()) != band.traversable_classes.end();
    if (ground) continue;
    const float value = it->getLogOdds();
    // The leaf's footprint in cells, as projectToGrid finds it.
    const int x0 = static_cast<int>(std::lround((it.getX() - half - grid.origin_x) / grid.resolution));
    const int y0 = static_cast<int>(std::lround((it.getY() - half - grid.origin_y) / grid.resolution));
    const int span = static_cast<int>(std::lround(it.getSize() / grid.resolution));
    for (int y = std::max(0, y0); y < std::min(grid.height, y0 + span); ++y)
      for (int x = std::max(0, x0); x < std::min(grid.width, x0 + span); ++x) {
        const size_t i = static_cast<size_t>(y) * grid.width + x;
        if (!known[i] || value > occupancy[i]) {
          known[i] = 1;
          occupancy[i] = value;
          cells_[i] = &it->semantics();
          log_free_[i] = static_cast<float>(logFree(value));
        }
      }
  }
}

SrleRay PlanarSemanticMap::cast(int x, int y, const PlanarRay& ray, double log_free_limit) const {
  SrleRay out;
  cast(x, y, ray, log_free_limit, out);
  return out;
}

void PlanarSemanticMap::cast(int x, int y, const PlanarRay& ray, double log_free_limit, SrleRay& out) const {
  out.runs.clear();
  out.elements = 0;
  double log_free = 0.0;
  for (const Eigen::Vector2i& o : ray.offsets) {
    if (log_free < log_free_limit) break;
    const int cx = x + o.x(), cy = y + o.y();
    const bool inside = cx >= 0 && cy >= 0 && cx < width_ && cy < height_;
    const size_t i = inside ? static_cast<size_t>(cy) * width_ + cx : 0;
    log_free += inside ? log_free_[i] : prior_log_free_;
    out.append(1, inside ? cells_[i] : prior_);
  }
}

}  // namespace roam
