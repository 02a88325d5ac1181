#ifndef SSMI_PLANNER_EXPLORATION_SUPERVISOR_H
#define SSMI_PLANNER_EXPLORATION_SUPERVISOR_H

#include <Eigen/Core>

#include <optional>
#include <vector>

#include "ssmi_planner/exploration_planner.h"
#include "ssmi_planner/planar_pose.h"
#include "ssmi_planner/robot_trail.h"

namespace roam {

struct ExplorationSupervisorOptions {
  /// Alg. 3; set exploration.min_goal_distance (e.g. 0.8 m) to skip the blind ring of
  /// unseen ground around the base.
  ExplorationOptions exploration;
  /// [m] radius of the disc the base covers (RobotTrail).
  double footprint_radius = 0.5;
  /// [m] a new look-around (a turn on the spot) is made only this far from the last one.
  double look_around_spacing = 1.0;
  /// Poses of a look-around: equal turns adding up to one full turn.
  int look_around_steps = 3;
  /// [s] after looking around with nothing reachable, keep re-planning this long before
  /// declaring the exploration done: the map may still be catching up with the camera.
  double give_up_after = 10.0;
};

/// What the robot should do next.
struct ExplorationDecision {
  /// kWait: nothing reachable right now, ask again later (the robot stands).
  enum class Kind { kFollowPath, kLookAround, kWait, kDone };
  Kind kind = Kind::kDone;
  std::vector<PlanarPose> path;  ///< to follow (kFollowPath, kLookAround)
  ExplorationPlan plan;          ///< the candidates that were scored (kFollowPath and kDone)
};

/// Drives Alg. 3 over a whole exploration run: remembers where the robot drove, plans
/// to the best frontier, turns on the spot to look around where nothing is reachable
/// yet (at the start every cell is unknown), and declares the exploration done when
/// nothing has been reachable for give_up_after seconds after looking around.
/// ROS-free; roam/SsmiPlanner calls it.
class ExplorationSupervisor {
 public:
  explicit ExplorationSupervisor(const ExplorationSupervisorOptions& options);

  /// Where the robot drove; decide() adds the robot's position itself, callers add the
  /// positions in between.
  RobotTrail& trail() { return trail_; }

  /// The next step from `robot` on the projected `grid` of `tree`, at time now_s [s]
  /// (any monotonic clock).
  ExplorationDecision decide(const SemanticOcTree& tree, const OccupancyGrid2D& grid, const PlanarPose& robot,
                             const SensorPattern& pattern, double now_s);

  /// The frontier cell the last kFollowPath decision drives to (or towards), if any.
  const std::optional<Eigen::Vector2d>& goal() const { return goal_; }
  /// Whether the current goal is no longer worth driving to: its cell is not a frontier
  /// any more (no unknown 8-neighbour, or not free) in `grid`.
  bool goalExplored(const OccupancyGrid2D& grid) const;

 private:
  ExplorationSupervisorOptions options_;
  RobotTrail trail_;
  std::optional<Eigen::Vector2d> last_look_around_;
  std::optional<Eigen::Vector2d> goal_;
  std::optional<double> nothing_since_;  ///< when nothing was reachable even after looking around
};

}  // namespace roam

#endif
