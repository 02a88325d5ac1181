#ifndef SSMI_PLANNER_MOTION_CHECK_H
#define SSMI_PLANNER_MOTION_CHECK_H

#include "semantic_octomap/grid_projection.h"
#include "ssmi_planner/planar_pose.h"

namespace roam {

/// The distance [m] from (x, y) to the nearest occupied cell of `grid` (to the cell's
/// square, not its centre), searched up to `max_distance`; max_distance when none is
/// nearer.
double distanceToOccupied(const OccupancyGrid2D& grid, double x, double y, double max_distance);

/// Whether driving at (linear, angular) for `horizon_s` seconds from `start` keeps a
/// circular base of `footprint_radius` off every occupied cell of `grid`, sampled along
/// the exact unicycle arc every `step_m` metres (and every 0.1 rad of turn). A base
/// that already touches an obstacle may move away from it (each sample must not come
/// closer than the start); turning on the spot is always clear.
bool motionIsClear(const OccupancyGrid2D& grid, double footprint_radius, const PlanarPose& start, double linear,
                   double angular, double horizon_s, double step_m = 0.05);

}  // namespace roam

#endif
