#ifndef ROAM_TEST_OFFICE_COVERAGE_H
#define ROAM_TEST_OFFICE_COVERAGE_H

// How the exploration rostests score a map: against the simulated office the robots
// drive in, inside its walls.
#include <ros/node_handle.h>

#include "roam_sim/ground_truth_metrics.h"
#include "roam_sim/ros/world_params.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {
namespace test {

/// The world a simulated robot's nodelet built, from its parameters (e.g. "/robot1/sim_robot").
inline sim::VoxelWorld simulatedWorld(const std::string& sim_node) {
  return sim::loadWorldFromParams(ros::NodeHandle(sim_node)).world;
}

/// `map` scored against the office `world`.
inline sim::MapMetrics officeMetrics(const SemanticOcTree& map, const sim::VoxelWorld& world) {
  sim::MetricsOptions box;
  // The floor's surface is at z = 0; the walls are 0.2 m thick inside the outer edge.
  const double half = 0.5 * (world.maxCorner().x() - world.minCorner().x());
  box.min_corner = Eigen::Vector3d(-half, -half, -0.2);
  box.max_corner = Eigen::Vector3d(half, half, 2.6);
  return sim::evaluateMap(map, world, box);
}

}  // namespace test
}  // namespace roam

#endif
