#ifndef SSMI_PLANNER_MOTION_CHECK_H
#define SSMI_PLANNER_MOTION_CHECK_H

#include "ssmi_planner/grid_path_planner.h"
#include "ssmi_planner/planar_pose.h"

namespace roam {

/// Whether driving at (linear, angular) for `horizon_s` seconds from `start` keeps the
/// base clear of the obstacles on `footprint`'s grid: a GridPathPlanner whose
/// robot_radius is the base's footprint radius plus half a cell (an occupied cell's
/// surface may lie half a cell closer than its centre). The arc is sampled every
/// `step_m` metres (and every 0.1 rad of turn). A base that already stands within the
/// footprint of an obstacle may move (it must be able to leave); turning on the spot is
/// always clear for a circular base.
bool motionIsClear(const GridPathPlanner& footprint, const OccupancyGrid2D& grid, const PlanarPose& start,
                   double linear, double angular, double horizon_s, double step_m = 0.05);

}  // namespace roam

#endif
