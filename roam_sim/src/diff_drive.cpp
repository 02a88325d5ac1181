#include "roam_sim/diff_drive.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace roam {
namespace sim {
namespace {

double approach(double current, double target, double max_change) {
  return current + std::clamp(target - current, -max_change, max_change);
}

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

void DiffDriveOptions::validate() const {
  auto positive = [](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("DiffDriveOptions: ") + name + " must be positive");
  };
  positive("max_linear_speed", max_linear_speed);
  positive("max_angular_speed", max_angular_speed);
  positive("max_linear_acceleration", max_linear_acceleration);
  positive("max_angular_acceleration", max_angular_acceleration);
  positive("footprint_radius", footprint_radius);
  if (!(body_min_z < body_max_z)) throw std::invalid_argument("DiffDriveOptions: body_min_z must be below body_max_z");
}

DiffDrive::DiffDrive(const DiffDriveOptions& options, const Pose2D& start) : options_(options), pose_(start) {
  options_.validate();
}

Pose2D DiffDrive::integrate(const Pose2D& s, double v, double w, double dt) {
  Pose2D p;
  const double turn = w * dt;
  if (std::fabs(turn) < 1e-9) {
    // Straight line; the arc formula's limit as w -> 0.
    p.x = s.x + v * dt * std::cos(s.yaw + turn / 2);
    p.y = s.y + v * dt * std::sin(s.yaw + turn / 2);
  } else {
    const double radius = v / w;
    p.x = s.x + radius * (std::sin(s.yaw + turn) - std::sin(s.yaw));
    p.y = s.y - radius * (std::cos(s.yaw + turn) - std::cos(s.yaw));
  }
  p.yaw = wrapAngle(s.yaw + turn);
  return p;
}

bool DiffDrive::collides(const Pose2D& pose, const World& world) const {
  // Sample the footprint disc's rim and centre at a few heights of the body band;
  // the spacing stays below 5 cm so no thin wall slips between samples.
  const double r = options_.footprint_radius;
  const int around = std::max(16, static_cast<int>(std::ceil(2 * M_PI * r / 0.05)));
  const int levels = std::max(2, static_cast<int>(std::ceil((options_.body_max_z - options_.body_min_z) / 0.05)) + 1);
  for (int k = 0; k < levels; ++k) {
    const double z = options_.body_min_z + (options_.body_max_z - options_.body_min_z) * k / (levels - 1);
    if (world.classAt(Eigen::Vector3d(pose.x, pose.y, z)) != 0) return true;
    for (int ring = 1; ring <= 2; ++ring)
      for (int i = 0; i < around; ++i) {
        const double a = 2 * M_PI * i / around, rr = r * ring / 2;
        if (world.classAt(Eigen::Vector3d(pose.x + rr * std::cos(a), pose.y + rr * std::sin(a), z)) != 0) return true;
      }
  }
  return false;
}

bool DiffDrive::step(double commanded_linear, double commanded_angular, double dt, const World* world) {
  if (!(dt > 0.0) || !std::isfinite(commanded_linear) || !std::isfinite(commanded_angular)) return true;
  const double v_target = std::clamp(commanded_linear, -options_.max_linear_speed, options_.max_linear_speed);
  const double w_target = std::clamp(commanded_angular, -options_.max_angular_speed, options_.max_angular_speed);
  v_ = approach(v_, v_target, options_.max_linear_acceleration * dt);
  w_ = approach(w_, w_target, options_.max_angular_acceleration * dt);
  const Pose2D next = integrate(pose_, v_, w_, dt);
  if (world && collides(next, *world)) {
    v_ = w_ = 0.0;
    return false;
  }
  pose_ = next;
  return true;
}

}  // namespace sim
}  // namespace roam
