#include "ssmi_planner/free_distance.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace roam {
namespace {

/// Exact Euclidean distance [cells] from every pixel of `mask` (nonzero: inside) to
/// the nearest zero pixel; a one-pixel border of `border` surrounds the mask. +inf
/// everywhere when no pixel is zero.
cv::Mat distanceInCells(const cv::Mat& mask, uint8_t border) {
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(border));
  if (cv::countNonZero(padded) == padded.rows * padded.cols)
    return cv::Mat(mask.rows, mask.cols, CV_32F, cv::Scalar(std::numeric_limits<float>::infinity()));
  cv::Mat distance;
  // L2 with the precise mask is Felzenszwalb & Huttenlocher's exact transform.
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return distance(cv::Rect(1, 1, mask.cols, mask.rows)).clone();
}

}  // namespace

FreeDistance FreeDistance::planar(const OccupancyGrid2D& grid, DistanceTo to) {
  FreeDistance d;
  d.width_ = grid.width;
  d.height_ = grid.height;
  if (grid.width == 0 || grid.height == 0) return d;
  cv::Mat inside(grid.height, grid.width, CV_8U);
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) {
      const int8_t c = grid.at(x, y);
      inside.at<uint8_t>(y, x) =
          (to == DistanceTo::kNotFree ? c == OccupancyGrid2D::kFree : c != OccupancyGrid2D::kOccupied) ? 255 : 0;
    }
  // Beyond the edge the map is unknown: boundary of the free space, but no obstacle.
  const cv::Mat cells = distanceInCells(inside, to == DistanceTo::kNotFree ? 0 : 255);
  d.distance_.resize(static_cast<size_t>(grid.width) * grid.height);
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x)
      d.distance_[static_cast<size_t>(y) * grid.width + x] =
          static_cast<float>(cells.at<float>(y, x) * grid.resolution);
  return d;
}

FreeDistance FreeDistance::volumetric(const SemanticOcTree& tree, const OccupancyGrid2D& grid,
                                      const GridProjectionOptions& band, double z) {
  FreeDistance d;
  d.width_ = grid.width;
  d.height_ = grid.height;
  if (grid.width == 0 || grid.height == 0) return d;
  const double res = tree.getResolution();
  // The voxel layers overlapping the band above the ground plane.
  const double lo = std::max(band.min_z, 0.0), hi = band.max_z;
  std::vector<int> layer_keys;
  for (int k = tree.coordToKey(lo) - 1; k <= tree.coordToKey(hi) + 1; ++k) {
    const double centre = tree.keyToCoord(static_cast<octomap::key_type>(k));
    if (centre + res / 2 > lo + 1e-9 && centre - res / 2 < hi - 1e-9) layer_keys.push_back(k);
  }
  d.distance_.assign(static_cast<size_t>(grid.width) * grid.height, 0.0f);
  if (layer_keys.empty()) return d;
  std::vector<cv::Mat> free;
  for (size_t l = 0; l < layer_keys.size(); ++l) free.push_back(cv::Mat::zeros(grid.height, grid.width, CV_8U));
  const int first = layer_keys.front(), last = layer_keys.back();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double half = it.getSize() / 2.0;
    const int k0 = std::max(first, static_cast<int>(tree.coordToKey(it.getZ() - half + res / 2)));
    const int k1 = std::min(last, static_cast<int>(tree.coordToKey(it.getZ() + half - res / 2)));
    if (k0 > k1) continue;
    const bool obstacle =
        tree.isNodeOccupied(*it) &&
        std::find(band.traversable_classes.begin(), band.traversable_classes.end(),
                  it->semantics().mostLikelyClass()) == band.traversable_classes.end();
    if (obstacle) continue;  // already outside the free space
    const int x0 = static_cast<int>(std::lround((it.getX() - half - grid.origin_x) / grid.resolution));
    const int y0 = static_cast<int>(std::lround((it.getY() - half - grid.origin_y) / grid.resolution));
    const int span = static_cast<int>(std::lround(it.getSize() / grid.resolution));
    for (int k = k0; k <= k1; ++k) {
      cv::Mat& m = free[k - first];
      for (int y = std::max(0, y0); y < std::min(grid.height, y0 + span); ++y)
        for (int x = std::max(0, x0); x < std::min(grid.width, x0 + span); ++x) m.at<uint8_t>(y, x) = 255;
    }
  }
  const int k_target = tree.coordToKey(z);
  std::vector<float> squared(d.distance_.size(), std::numeric_limits<float>::infinity());
  for (size_t l = 0; l < layer_keys.size(); ++l) {
    const cv::Mat cells = distanceInCells(free[l], 0);
    const float dz = static_cast<float>(layer_keys[l] - k_target);
    for (int y = 0; y < grid.height; ++y)
      for (int x = 0; x < grid.width; ++x) {
        const float c = cells.at<float>(y, x);
        float& s = squared[static_cast<size_t>(y) * grid.width + x];
        s = std::min(s, dz * dz + c * c);
      }
  }
  for (size_t i = 0; i < squared.size(); ++i) d.distance_[i] = static_cast<float>(std::sqrt(squared[i]) * res);
  return d;
}

}  // namespace roam
