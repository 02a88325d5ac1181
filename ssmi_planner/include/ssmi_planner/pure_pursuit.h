#ifndef SSMI_PLANNER_PURE_PURSUIT_H
#define SSMI_PLANNER_PURE_PURSUIT_H

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "ssmi_planner/planar_pose.h"

namespace roam {

struct PurePursuitOptions {
  double lookahead = 0.4;              ///< [m] distance to the point steered at (corners are cut by ~0.3 of it)
  double max_linear_speed = 0.5;       ///< [m/s]
  double max_angular_speed = 1.0;      ///< [rad/s]
  double rotate_in_place_angle = 0.8;  ///< [rad] farther off the heading, turn on the spot first
  double angular_gain = 2.0;           ///< [1/s] turning on the spot: w = gain * heading error
  double slow_down_distance = 0.8;     ///< [m] the speed ramps down linearly within this of the goal
  double min_linear_speed = 0.1;       ///< [m/s] floor of that ramp, so the goal is reached
  double goal_tolerance = 0.25;        ///< [m]
  double yaw_tolerance = 0.1;          ///< [rad] turning on the spot
  /// stepKeepingClear: once the lookahead's command was not clear, the path is tracked
  /// closely until the robot has progressed this many poses along it.
  int close_tracking_poses = 5;
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// What to drive now.
struct PurePursuitCommand {
  double linear = 0.0;   ///< [m/s]
  double angular = 0.0;  ///< [rad/s]
  bool reached = false;  ///< the path is done; the command is zero
  double remaining = 0.0;  ///< [m] along the path from the robot's progress point to its end
};

/// Pure-pursuit path tracking for a differential drive (Coulter 1992): steer along the
/// circular arc through the path point one lookahead ahead, w = 2 v sin(alpha) / L,
/// turning on the spot first when that point lies far off the heading.
///
/// A path whose poses all share one position (within the goal tolerance of the first)
/// is a turn on the spot through their headings in order (a look-around); for any
/// other path only the positions matter.
class PurePursuit {
 public:
  explicit PurePursuit(const PurePursuitOptions& options = PurePursuitOptions());

  /// Replaces the path (empty: nothing to follow, step() reports reached).
  void setPath(std::vector<PlanarPose> path);
  const std::vector<PlanarPose>& path() const { return path_; }
  /// Index of the path pose the robot has progressed to (never decreases).
  std::size_t progress() const { return progress_; }
  bool turningOnTheSpot() const { return turn_on_spot_; }

  /// The command for the robot at `robot`.
  PurePursuitCommand step(const PlanarPose& robot) { return step(robot, options_.lookahead); }
  /// The same with another lookahead [m] (a short one tracks the path closely, e.g.
  /// where the long one would cut a corner into an obstacle).
  PurePursuitCommand step(const PlanarPose& robot, double lookahead);
  /// The command for the robot at `robot` that `clear` accepts (e.g. motionIsClear on
  /// the newest grid): where the lookahead's command is not clear (its arc would cut a
  /// corner into an obstacle) the path is tracked with `close_lookahead` (e.g. a cell)
  /// instead, and stays so for the next close_tracking_poses poses of progress.
  /// Switching back at once alternates the two: the close command turns the robot on the
  /// spot towards the path, which brings the lookahead's target off the heading, so its
  /// command becomes a turn on the spot the other way, which is always clear, and then
  /// its arc again, which is not: the robot turned back and forth in place, in team runs
  /// for up to 30 s, until its planner gave up on the row. A close command that is not
  /// clear either is driven at half or a quarter of its speed with the same turn rate, or
  /// as a turn on the spot, whichever `clear` accepts first (in explore runs the base
  /// drove close commands that were not clear into door leaves); where nothing but
  /// standing is left, the follower's watchdog ends the stand-off.
  PurePursuitCommand stepKeepingClear(const PlanarPose& robot,
                                      const std::function<bool(const PurePursuitCommand&)>& clear,
                                      double close_lookahead);

 private:
  PurePursuitCommand turnStep(const PlanarPose& robot);
  double remainingFrom(std::size_t index, const PlanarPose& robot) const;

  PurePursuitOptions options_;
  std::vector<PlanarPose> path_;
  std::size_t progress_ = 0;
  bool turn_on_spot_ = false;
  std::optional<std::size_t> close_until_;  ///< tracking closely until this progress
};

}  // namespace roam

#endif
