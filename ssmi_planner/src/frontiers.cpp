#include "ssmi_planner/frontiers.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>

namespace roam {

Eigen::Vector2d cellCentre(const OccupancyGrid2D& grid, const Eigen::Vector2i& cell) {
  return {grid.origin_x + (cell.x() + 0.5) * grid.resolution, grid.origin_y + (cell.y() + 0.5) * grid.resolution};
}

std::vector<Frontier> findFrontiers(const OccupancyGrid2D& grid, const FrontierOptions& options) {
  std::vector<Frontier> frontiers;
  if (grid.width == 0 || grid.height == 0) return frontiers;
  cv::Mat free(grid.height, grid.width, CV_8U), unknown(grid.height, grid.width, CV_8U);
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) {
      free.at<uint8_t>(y, x) = grid.at(x, y) == OccupancyGrid2D::kFree ? 255 : 0;
      unknown.at<uint8_t>(y, x) = grid.at(x, y) == OccupancyGrid2D::kUnknown ? 255 : 0;
    }
  // The grid's outer border counts as unknown: space beyond the map is unexplored.
  cv::Mat unknown_near;
  cv::dilate(unknown, unknown_near, cv::Mat::ones(3, 3, CV_8U), cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::Mat edge = free & unknown_near;

  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(edge, labels, stats, centroids, 8, CV_32S);
  std::vector<Frontier> by_label(count);
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) {
      const int label = labels.at<int>(y, x);
      if (label > 0) by_label[label].cells.emplace_back(x, y);
    }
  for (int label = 1; label < count; ++label) {
    Frontier& f = by_label[label];
    if (static_cast<int>(f.cells.size()) < options.min_cells) continue;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2i& c : f.cells) sum += cellCentre(grid, c);
    f.centroid = sum / static_cast<double>(f.cells.size());
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2i& c : f.cells) {
      const double d = (cellCentre(grid, c) - f.centroid).squaredNorm();
      if (d < best) {
        best = d;
        f.goal = c;
      }
    }
    frontiers.push_back(std::move(f));
  }
  return frontiers;
}

bool unknownNear(const OccupancyGrid2D& grid, const Eigen::Vector2d& point, double radius) {
  const int reach = static_cast<int>(std::ceil(radius / grid.resolution));
  int px, py;
  const bool inside = grid.cellOf(point.x(), point.y(), px, py);
  if (!inside) return true;
  for (int y = py - reach; y <= py + reach; ++y)
    for (int x = px - reach; x <= px + reach; ++x) {
      if (std::hypot(x - px, y - py) * grid.resolution > radius) continue;
      if (x < 0 || y < 0 || x >= grid.width || y >= grid.height || grid.at(x, y) == OccupancyGrid2D::kUnknown)
        return true;
    }
  return false;
}

}  // namespace roam
