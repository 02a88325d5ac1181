#ifndef SSMI_PLANNER_VIEWPOINT_PATH_H
#define SSMI_PLANNER_VIEWPOINT_PATH_H

#include <Eigen/Geometry>

#include <vector>

#include "semantic_octomap/grid_projection.h"
#include "ssmi_planner/grid_path_planner.h"
#include "ssmi_planner/planar_pose.h"
#include "ssmi_planner/robot_trail.h"

namespace roam {

struct ViewpointPathOptions {
  GridPathOptions path;
  /// [m] Alg. 4 keeps every pose on a free cell, not clear of the robot's radius: a
  /// viewpoint the robot cannot stand on moves to the nearest cell it can reach within
  /// this distance, and is skipped when there is none.
  double max_shift = 1.0;

  /// Throws std::invalid_argument for a negative or non-finite max_shift.
  void validate() const;
};

/// The follower's path through a trajectory of viewpoints.
struct ViewpointPath {
  /// From the start through every visited viewpoint; empty (and so are `visited` and
  /// `stops`) when no viewpoint is reachable away from the start cell.
  std::vector<PlanarPose> poses;
  std::vector<int> visited;  ///< indices of the viewpoints it passes, in order
  std::vector<int> stops;    ///< index in `poses` of each visited viewpoint
};

/// Executes optimised viewpoints X_{t+1:t+T} as Sec. 6.6.1 does: A* on the projected map
/// (8-connected, obstacles inflated by the robot radius) from the start to the first
/// viewpoint and from each viewpoint to the next. Every pose after the start lies on a
/// cell the robot fits on, consecutive poses are neighbouring cells, and at a viewpoint
/// the pose carries the viewpoint's heading (elsewhere the heading of the last step).
/// A viewpoint on a cell the robot reaches is reached at its exact position; a shifted
/// one at the centre of the cell it moved to; one that coincides with the previous stop
/// only turns the heading there.
ViewpointPath pathThroughViewpoints(const OccupancyGrid2D& grid, const PlanarPose& start,
                                    const std::vector<Eigen::Isometry3d>& viewpoints,
                                    const ViewpointPathOptions& options);

/// The grid Alg. 4 and the A* between viewpoints work on: the projected map with the
/// ground the robot drove over (`trail`) and the frontier path's cells set free where
/// unknown, ground the planner already drove or planned on (roam/ViewpointOptimizer).
OccupancyGrid2D gridWithPlannerKnowledge(const OccupancyGrid2D& projected, const RobotTrail& trail,
                                         const std::vector<PlanarPose>& frontier_path);

/// [m] length of the polyline through the poses' positions.
double pathLength(const std::vector<PlanarPose>& path);

}  // namespace roam

#endif
