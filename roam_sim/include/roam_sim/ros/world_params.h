#ifndef ROAM_SIM_ROS_WORLD_PARAMS_H
#define ROAM_SIM_ROS_WORLD_PARAMS_H

// The world parameters every roam_sim node reads the same way (roam/SimRobot,
// roam/GroundTruthMetrics), so that nodes given the same parameters build the same world.

#include <ros/node_handle.h>

#include "roam_sim/world_loader.h"

namespace roam {
namespace sim {

/// Reads ~world, ~world_seed, ~world_size, ~world_resolution, ~world_door_width and
/// ~class_rules (defaults:
/// those of WorldSpec). Throws std::invalid_argument naming the parameter when one is
/// malformed (negative seed, size or resolution; world_resolution set but not positive).
WorldSpec worldSpecFromParams(const ros::NodeHandle& private_nh);

/// loadWorld(worldSpecFromParams(private_nh)); every failure, a file that cannot be read
/// included, is a std::invalid_argument naming ~world (a node cannot start without it).
LoadedWorld loadWorldFromParams(const ros::NodeHandle& private_nh);

}  // namespace sim
}  // namespace roam

#endif
