#ifndef SSMI_PLANNER_EXPLORATION_PLANNER_H
#define SSMI_PLANNER_EXPLORATION_PLANNER_H

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "ssmi_planner/frontiers.h"
#include "ssmi_planner/grid_path_planner.h"
#include "ssmi_planner/trajectory_information.h"

namespace roam {

/// How a candidate path is valued: the SSMI or the binary (FSMI-style) information
/// observed along it, or the size of the frontier it leads to.
enum class ExplorationObjective { kSsmi, kFsmi, kFrontier };
/// "ssmi" | "fsmi" | "frontier"; throws std::invalid_argument.
ExplorationObjective explorationObjectiveFromString(const std::string& name);

struct ExplorationOptions {
  ExplorationObjective objective = ExplorationObjective::kSsmi;
  FrontierOptions frontiers;
  GridPathOptions path;
  double pose_spacing = 1.0;   ///< [m] viewpoints along a path at which the sensor observes
  double terminal_cost = 1.0;  ///< [m] q(X) of (4.2), added to the path length
  /// [m] frontiers whose goal cell is nearer to the robot are not candidates (the unseen
  /// ground right around a robot whose camera looks ahead is no place to go).
  double min_goal_distance = 0.0;
  /// [m] a frontier the robot cannot reach (e.g. behind a door that looks too narrow from
  /// afar) is approached instead: a path to the reachable cell nearest to it, if that lies
  /// within this distance of the frontier. 0: unreachable frontiers are skipped.
  double max_approach_distance = 8.0;
  /// The sensor on the base (base frame: x forward, z up, at z = 0 of the world).
  Eigen::Isometry3d base_T_sensor = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.5));
  double shared_near_range = 1.0;  ///< see TrajectoryInformationOptions
};

struct ExplorationCandidate {
  Frontier frontier;
  std::vector<Eigen::Vector2d> path;  ///< [m] cell centres, from the robot to the frontier
  bool approach = false;              ///< the path ends short of the frontier (max_approach_distance)
  double length = 0.0;                ///< [m]
  double value = 0.0;                 ///< information [nats] or frontier cells
  double score = 0.0;                 ///< value / (length + terminal cost), eq. (4.2)
};

struct ExplorationPlan {
  std::vector<ExplorationCandidate> candidates;  ///< one per reachable frontier
  int best = -1;                                 ///< index of the highest score; -1: none reachable
};

/// Alg. 3: frontiers of the projected map, an A* path to each, each path valued by
/// its objective over its length, and the path with the HIGHEST score chosen
/// (DESIGN §5: the published code took the minimum).
ExplorationPlan planExploration(const SemanticOcTree& tree, const OccupancyGrid2D& grid, const Eigen::Vector2d& robot_xy,
                                const SensorPattern& pattern, const ExplorationOptions& options);

/// Sensor poses every `spacing` metres along a path (and at its end), heading along it.
std::vector<Eigen::Isometry3d> viewpointsAlong(const std::vector<Eigen::Vector2d>& path, double spacing,
                                               const Eigen::Isometry3d& base_T_sensor);

}  // namespace roam

#endif
