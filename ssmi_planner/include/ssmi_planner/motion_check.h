#ifndef SSMI_PLANNER_MOTION_CHECK_H
#define SSMI_PLANNER_MOTION_CHECK_H

#include <Eigen/Core>

#include <vector>

#include "semantic_octomap/grid_projection.h"
#include "ssmi_planner/planar_pose.h"

namespace roam {

/// The distance [m] from (x, y) to the nearest occupied cell of `grid` (to the cell's
/// square, not its centre), searched up to `max_distance`; max_distance when none is
/// nearer.
double distanceToOccupied(const OccupancyGrid2D& grid, double x, double y, double max_distance);

/// The centres of the occupied cells of `grid` whose squares lie within max_distance of (x, y).
std::vector<Eigen::Vector2d> occupiedCellsWithin(const OccupancyGrid2D& grid, double x, double y, double max_distance);

/// distanceToOccupied outside the occupied cells; inside one, minus the distance to the
/// nearest cell that is not occupied (how deep the point lies in the obstacle), searched
/// up to max_distance (-max_distance when none is nearer).
double signedDistanceToOccupied(const OccupancyGrid2D& grid, double x, double y, double max_distance);

/// Whether driving at (linear, angular) for `horizon_s` seconds from `start` keeps a
/// circular base of `footprint_radius` off every occupied cell of `grid`, sampled along
/// the exact unicycle arc every `step_m` metres (and every 0.1 rad of turn), with a
/// margin of `padding` around it that a base outside it does not enter. A base already
/// inside the padding may move within it but not onto an obstacle (the planner's paths
/// keep robot_radius to cell centres, which in 0.2 m cells can be as little as the
/// padded footprint to the cells' squares, so a base following them enters the padding
/// at times and would otherwise stand there). A base that already touches an obstacle
/// may move away from it or along it, never closer (each sample's
/// signedDistanceToOccupied at least the start's: a base whose centre stands on an
/// occupied cell, an obstacle mapped late, may not drive deeper into it). Turning on the
/// spot is always clear.
bool motionIsClear(const OccupancyGrid2D& grid, double footprint_radius, double padding, const PlanarPose& start,
                   double linear, double angular, double horizon_s, double step_m = 0.05);

}  // namespace roam

#endif
