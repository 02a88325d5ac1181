#ifndef ROAM_EXPERIMENTS_EXPLORATION_LOOP_H
#define ROAM_EXPERIMENTS_EXPLORATION_LOOP_H

// A closed single-robot exploration loop in one process, stepped in distance and
// simulated time instead of the wall clock: scan (SimulatedSensor) -> map
// (LabelledCloudIntegrator, as roam/SemanticMapping) -> plan (ExplorationSupervisor,
// as roam/SsmiPlanner; for kGradient Alg. 4 on the frontier path, as
// roam/ViewpointOptimizer) -> move along the path at fixed spacing. The experiments of
// Fig. 4.4, 4.8b, 5.4 and Table 5.1 run it many times (tools/run_exploration.cpp).

#include <cstdint>
#include <string>
#include <vector>

#include "roam_experiments/simulated_sensor.h"
#include "roam_experiments/world_clearance.h"
#include "roam_sim/ground_truth_metrics.h"
#include "semantic_octomap/grid_projection.h"
#include "semantic_octomap/labelled_cloud_integrator.h"
#include "semantic_octomap/semantic_octree.h"
#include "ssmi_planner/exploration_supervisor.h"
#include "ssmi_planner/viewpoint_optimizer.h"
#include "ssmi_planner/viewpoint_path.h"

namespace roam {
namespace experiments {

/// How the robot chooses where to go: Alg. 3 with one of its objectives, or (kGradient,
/// Sec. 5.5) the frontier path as the initial trajectory of Alg. 4.
enum class Method { kFrontier, kFsmi, kSsmi, kGradient };
/// "frontier" | "fsmi" | "ssmi" | "gradient"; throws std::invalid_argument.
Method methodFromString(const std::string& name);
std::string toString(Method method);

struct ExplorationLoopOptions {
  SemanticOcTreeOptions map;
  InsertionOptions insertion{InsertionMode::kFast, 10.0};
  GridProjectionOptions projection;
  SimulatedSensorOptions sensor;
  /// The rays the planner values per viewpoint (the sensor's, or a subset of them).
  SensorPattern planner_pattern;
  /// Alg. 3 over the run; its objective and base_T_sensor are set from the method and
  /// the sensor.
  ExplorationSupervisorOptions supervisor;
  /// kGradient: Alg. 4 (its band is set to `projection`), T poses, and the A* through them.
  ViewpointOptimizerOptions optimizer;
  int num_poses = 5;
  double min_path_length = 0.5;  ///< [m] shorter frontier paths are driven as they are
  ViewpointPathOptions viewpoint_path;
  /// Ground truth scored every `record_every` metres (and at the start and the end).
  sim::MetricsOptions metrics;
  double budget = 40.0;        ///< [m] of travel
  double step = 0.25;          ///< [m] a scan after every step along a path
  double turn_step = 0.6;      ///< [rad] and every this much of turning on the spot
  double speed = 0.5;          ///< [m/s] simulated time: travel / speed + turns / turn_speed
  double turn_speed = 1.0;     ///< [rad/s]
  double wait_period = 1.0;    ///< [s] a kWait decision stands this long, scanning
  double check_every = 1.0;    ///< [m] the goal is checked (seen on the way: plan again) this often
  double record_every = 0.5;   ///< [m]
  int max_decisions = 400;     ///< a guard against a loop that never travels
};

/// The state after a stretch of the run.
struct ExplorationSample {
  double distance = 0.0;  ///< [m] travelled
  double time = 0.0;      ///< [s] simulated
  int decisions = 0;      ///< plans made so far
  double clearance = 0.0; ///< [m] of the robot's position to the nearest world obstacle
  sim::MapMetrics metrics;
};

struct ExplorationRun {
  std::vector<ExplorationSample> samples;  ///< in order of distance; the last is the final map
  bool done = false;                       ///< the supervisor declared the exploration done
  int collisions = 0;                      ///< steps refused because the world was closer than the footprint
  /// [m] mean of the world clearance over the positions the robot drove through (Table 5.1).
  double mean_clearance = 0.0;
};

/// Explores `world` from `start` with `method` until the budget is travelled, the
/// supervisor is done, or max_decisions. Deterministic for a given `seed` (frame noise).
/// Throws std::invalid_argument for bad options.
ExplorationRun runExploration(const sim::World& world, const WorldClearance& clearance, const PlanarPose& start,
                              Method method, const ExplorationLoopOptions& options, uint64_t seed);

}  // namespace experiments
}  // namespace roam

#endif
