#ifndef SSMI_PLANNER_PATH_BLOCKAGE_H
#define SSMI_PLANNER_PATH_BLOCKAGE_H

#include <cstddef>
#include <optional>
#include <vector>

#include "ssmi_planner/grid_path_planner.h"
#include "ssmi_planner/planar_pose.h"

namespace roam {

/// The first pose of `path`, from index `from` on and up to `check_distance` metres along
/// it, where the path runs into an obstacle of `planner`'s grid (a grid newer than the
/// one the path was planned on): a pose near an obstacle (GridPathPlanner::nearObstacle)
/// once the path has been in the clear (a pose not near one, more than
/// `robot_radius` from `robot`). Before that the path is leaving the inflation the robot
/// stands in, and a pose near an obstacle blocks only where it comes closer to an
/// occupied cell than the pose before it (for the first, the pose before `from`, or
/// the robot's cell when there is none), the rule
/// GridPathPlanner::plan keeps on its way out: a path that left a brushed wall was
/// exempt as a whole before, and explore runs showed one leading from 0.29 m straight
/// through cells of the follower's obstacle layer. nullopt: nothing blocks it.
std::optional<std::size_t> firstBlockedPose(const GridPathPlanner& planner, const std::vector<PlanarPose>& path,
                                            std::size_t from, const PlanarPose& robot, double robot_radius,
                                            double check_distance);

}  // namespace roam

#endif  // SSMI_PLANNER_PATH_BLOCKAGE_H
