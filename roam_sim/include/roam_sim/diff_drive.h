#ifndef ROAM_SIM_DIFF_DRIVE_H
#define ROAM_SIM_DIFF_DRIVE_H

#include "roam_sim/world.h"

namespace roam {
namespace sim {

/// A planar pose of a ground robot's base in the world (z = base height above z = 0).
struct Pose2D {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

/// Limits and footprint of a differential-drive base (Husky-like defaults).
struct DiffDriveOptions {
  double max_linear_speed = 1.0;          ///< [m/s]
  double max_angular_speed = 1.5;         ///< [rad/s]
  double max_linear_acceleration = 1.0;   ///< [m/s^2]
  double max_angular_acceleration = 3.0;  ///< [rad/s^2]
  double footprint_radius = 0.5;          ///< [m] circle around the base origin
  double body_min_z = 0.15;               ///< [m] the body's height band: solids below
  double body_max_z = 0.8;                ///<     (floor, kerbs lower than this) don't collide
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// Unicycle kinematics of a differential drive: commanded (v, w) are clamped to the
/// speed limits, approached within the acceleration limits, and integrated exactly
/// (a circular arc per step). A step that would put the footprint into a solid is
/// not taken: the robot stops there (velocities zero) and reports the collision.
class DiffDrive {
 public:
  explicit DiffDrive(const DiffDriveOptions& options, const Pose2D& start = Pose2D());

  /// Advances by dt [s] towards the commanded velocities; returns false on a collision.
  bool step(double commanded_linear, double commanded_angular, double dt, const World* world);

  const Pose2D& pose() const { return pose_; }
  const DiffDriveOptions& options() const { return options_; }
  double linearVelocity() const { return v_; }
  double angularVelocity() const { return w_; }
  /// Whether the footprint at `pose` touches a solid of `world` in the body's band.
  bool collides(const Pose2D& pose, const World& world) const;

  /// The exact pose after moving at constant (v, w) for dt from `start`.
  static Pose2D integrate(const Pose2D& start, double v, double w, double dt);

 private:
  DiffDriveOptions options_;
  Pose2D pose_;
  double v_ = 0.0, w_ = 0.0;
};

}  // namespace sim
}  // namespace roam

#endif
