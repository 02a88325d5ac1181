#ifndef ROAM_CONSENSUS_ROW_PROGRESS_H
#define ROAM_CONSENSUS_ROW_PROGRESS_H

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "semantic_octomap/grid_projection.h"
#include "ssmi_planner/sensor_pattern.h"

namespace roam {

struct RowProgressOptions {
  /// [m] How far along each ray the row's views count: the depth the camera maps the
  /// ground reliably at, not its nominal range (far cells may stay unknown for good).
  double range = 4.0;
  /// The row has done its job once fewer than this fraction of the unknown cells it
  /// would see when the round ended are still unknown.
  double done_fraction = 0.2;

  /// Throws std::invalid_argument unless range > 0 and 0 <= done_fraction < 1.
  void validate() const;
};

/// How much of its job the robot's own row of a team plan (Alg. 7) still has to do.
/// A robot is ready for the next planning round (Alg. 8, CHECKREADY) once most of the
/// ground its row's viewpoints would see on the projected team map has been seen by
/// the teammates or by its own camera on the way; it keeps driving while the team
/// plans, as roam/SsmiPlanner re-plans once its goal has been seen on the way.
///
/// Counted in the plane: the sensor pattern's rays projected onto the ground, cast
/// from every viewpoint through the grid up to `range` or the first obstacle cell;
/// the unknown cells met (outside the grid is unknown) are counted once. A fraction of
/// the row's information (eq. 4.6) would not tell "seen": under the default clamping
/// known free space keeps much of it (measured once, with a TrajectoryInformation
/// variant of test_row_progress: 0.54 of a row's information was left once everything
/// it looks at had been mapped free).
class RowProgress {
 public:
  /// Throws std::invalid_argument for bad options or a pattern without horizontal rays.
  RowProgress(const SensorPattern& pattern, RowProgressOptions options);

  /// A new row: its viewpoints (world_T_sensor) and the unknown cells they see on `grid`.
  void start(const OccupancyGrid2D& grid, const std::vector<Eigen::Isometry3d>& viewpoints);
  /// The unknown cells of `grid` the row's viewpoints would see.
  size_t unknownInView(const OccupancyGrid2D& grid) const;
  /// unknownInView(grid) < done_fraction x the count at start(); true without a row
  /// or when it saw nothing unknown to begin with.
  bool done(const OccupancyGrid2D& grid) const;
  size_t initialUnknown() const { return initial_; }

 private:
  struct PlanarRay {
    Eigen::Vector2d origin, direction;
  };

  std::vector<Eigen::Vector3d> directions_;  ///< the pattern's rays, sensor frame
  RowProgressOptions options_;
  std::vector<PlanarRay> rays_;
  size_t initial_ = 0;
};

}  // namespace roam

#endif
