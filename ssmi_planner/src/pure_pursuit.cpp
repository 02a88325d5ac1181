#include "ssmi_planner/pure_pursuit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace roam {

namespace {

double distance(const PlanarPose& a, const PlanarPose& b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// `command` where `clear` accepts it; else the same turn rate at half, then a quarter
/// of its speed (a tighter arc: the base turns away before it gets closer); else that
/// turn on the spot, which is always clear for a round base.
PurePursuitCommand clearOrSlower(PurePursuitCommand command,
                                 const std::function<bool(const PurePursuitCommand&)>& clear) {
  if (command.reached || clear(command)) return command;
  for (double scale : {0.5, 0.25}) {
    PurePursuitCommand slower = command;
    slower.linear *= scale;
    if (clear(slower)) return slower;
  }
  command.linear = 0.0;
  return command;
}

}  // namespace

void PurePursuitOptions::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(std::string(name) + " must be positive");
  };
  positive(lookahead, "lookahead");
  positive(max_linear_speed, "max_linear_speed");
  positive(max_angular_speed, "max_angular_speed");
  positive(rotate_in_place_angle, "rotate_in_place_angle");
  positive(angular_gain, "angular_gain");
  positive(slow_down_distance, "slow_down_distance");
  positive(goal_tolerance, "goal_tolerance");
  positive(yaw_tolerance, "yaw_tolerance");
  if (!(min_linear_speed >= 0.0 && min_linear_speed <= max_linear_speed))
    throw std::invalid_argument("min_linear_speed must be in [0, max_linear_speed]");
  if (close_tracking_poses < 0) throw std::invalid_argument("close_tracking_poses must not be negative");
}

PurePursuit::PurePursuit(const PurePursuitOptions& options) : options_(options) { options_.validate(); }

void PurePursuit::setPath(std::vector<PlanarPose> path) {
  path_ = std::move(path);
  progress_ = 0;
  close_until_.reset();
  turn_on_spot_ = !path_.empty() && std::all_of(path_.begin(), path_.end(), [&](const PlanarPose& p) {
    return distance(p, path_.front()) <= options_.goal_tolerance;
  });
}

double PurePursuit::remainingFrom(std::size_t index, const PlanarPose& robot) const {
  double d = distance(robot, path_[index]);
  for (std::size_t i = index + 1; i < path_.size(); ++i) d += distance(path_[i - 1], path_[i]);
  return d;
}

PurePursuitCommand PurePursuit::turnStep(const PlanarPose& robot) {
  PurePursuitCommand command;
  while (progress_ < path_.size() && std::fabs(wrapAngle(path_[progress_].yaw - robot.yaw)) <= options_.yaw_tolerance)
    ++progress_;
  if (progress_ == path_.size()) {
    command.reached = true;
    return command;
  }
  const double error = wrapAngle(path_[progress_].yaw - robot.yaw);
  command.angular = std::clamp(options_.angular_gain * error, -options_.max_angular_speed, options_.max_angular_speed);
  // Keep turning fast enough to finish: the gain alone would creep near the target.
  const double min_turn = 0.2 * options_.max_angular_speed;
  if (std::fabs(command.angular) < min_turn) command.angular = std::copysign(min_turn, error);
  command.remaining = 0.0;
  return command;
}

PurePursuitCommand PurePursuit::step(const PlanarPose& robot, double lookahead) {
  if (path_.empty()) return PurePursuitCommand{0.0, 0.0, true, 0.0};
  if (turn_on_spot_) return turnStep(robot);

  PurePursuitCommand command;
  const PlanarPose& goal = path_.back();
  if (distance(robot, goal) <= options_.goal_tolerance) {
    progress_ = path_.size() - 1;
    command.reached = true;
    return command;
  }
  // Progress: the nearest pose at or after the current one, searched a little ahead
  // only, so a path that passes near itself is not short-cut.
  const double window = 2.0 * options_.lookahead;  // the progress search, not the steering
  std::size_t best = progress_;
  double travelled = 0.0;
  for (std::size_t i = progress_ + 1; i < path_.size() && travelled <= window; ++i) {
    travelled += distance(path_[i - 1], path_[i]);
    if (distance(robot, path_[i]) < distance(robot, path_[best])) best = i;
  }
  progress_ = best;
  std::size_t target = progress_;
  while (target + 1 < path_.size() && distance(robot, path_[target]) < lookahead) ++target;

  const double dx = path_[target].x - robot.x, dy = path_[target].y - robot.y;
  const double alpha = wrapAngle(std::atan2(dy, dx) - robot.yaw);
  command.remaining = remainingFrom(progress_, robot);
  if (std::fabs(alpha) > options_.rotate_in_place_angle) {
    command.angular = std::clamp(options_.angular_gain * alpha, -options_.max_angular_speed, options_.max_angular_speed);
    return command;
  }
  const double ramp = std::min(1.0, command.remaining / options_.slow_down_distance);
  double v = std::max(options_.min_linear_speed, options_.max_linear_speed * ramp);
  const double chord = std::max(std::hypot(dx, dy), 1e-6);
  const double curvature = 2.0 * std::sin(alpha) / chord;
  // Keep the arc when the turn rate saturates: slow down instead of cutting the corner.
  if (std::fabs(v * curvature) > options_.max_angular_speed) v = options_.max_angular_speed / std::fabs(curvature);
  command.linear = v;
  command.angular = v * curvature;
  return command;
}

PurePursuitCommand PurePursuit::stepKeepingClear(const PlanarPose& robot,
                                                 const std::function<bool(const PurePursuitCommand&)>& clear,
                                                 double close_lookahead) {
  if (!close_until_ || progress_ >= *close_until_) {
    close_until_.reset();
    const PurePursuitCommand command = step(robot);
    if (command.reached || clear(command)) return command;
    close_until_ = progress_ + static_cast<std::size_t>(options_.close_tracking_poses);
  }
  return clearOrSlower(step(robot, close_lookahead), clear);
}

}  // namespace roam
