#ifndef SSMI_PLANNER_VIEWPOINT_GRID_H
#define SSMI_PLANNER_VIEWPOINT_GRID_H

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

#include "semantic_octomap/grid_projection.h"
#include "ssmi_planner/free_distance.h"

namespace roam {

/// The viewpoint grid G of Def. 4 for a ground robot: positions at the centres of the
/// projected map's cells where the robot can stand (maximum-likelihood free, free
/// distance d > 0), at the ground plane z = 0, times a finite set R of orientations:
/// `num_orientations` headings (yaw about z) evenly spaced over the circle, the first
/// along +x. A viewpoint V is a base pose; its sensor sits at V * base_T_sensor.
class ViewpointGrid {
 public:
  /// Throws std::invalid_argument unless num_orientations >= 1.
  ViewpointGrid(const OccupancyGrid2D& grid, const FreeDistance& free_distance, int num_orientations);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  int numOrientations() const { return static_cast<int>(yaws_.size()); }
  double yaw(int r) const { return yaws_[r]; }
  const Eigen::Matrix3d& rotation(int r) const { return rotations_[r]; }

  bool valid(int x, int y) const {
    return x >= 0 && y >= 0 && x < width_ && y < height_ && valid_[static_cast<size_t>(y) * width_ + x];
  }
  Eigen::Vector3d position(int x, int y) const {
    return Eigen::Vector3d(origin_x_ + (x + 0.5) * resolution_, origin_y_ + (y + 0.5) * resolution_, 0.0);
  }
  Eigen::Isometry3d pose(int x, int y, int r) const;
  /// The cell holding (px, py); false outside the grid.
  bool cellOf(double px, double py, int& x, int& y) const;

  /// Cell indices on the world lattice of the map's voxels (cell x of this grid is
  /// worldX(x)), the same for every grid projected from a map of this resolution
  /// whatever its extent: keys of what is cached between planning steps.
  int64_t worldX(int x) const { return world_x0_ + x; }
  int64_t worldY(int y) const { return world_y0_ + y; }

 private:
  int width_, height_;
  double origin_x_, origin_y_, resolution_;
  int64_t world_x0_, world_y0_;
  std::vector<double> yaws_;
  std::vector<Eigen::Matrix3d> rotations_;
  std::vector<uint8_t> valid_;
};

}  // namespace roam

#endif
