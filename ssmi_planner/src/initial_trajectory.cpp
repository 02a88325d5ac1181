#include "ssmi_planner/initial_trajectory.h"

#include <cmath>
#include <stdexcept>

namespace roam {

std::vector<Eigen::Isometry3d> resamplePath(const std::vector<Eigen::Vector2d>& path, int T) {
  if (T < 1) throw std::invalid_argument("resamplePath: T must be at least 1");
  std::vector<Eigen::Isometry3d> poses;
  if (path.empty()) return poses;
  std::vector<double> along(path.size(), 0.0);  // arc length at each point
  for (size_t i = 1; i < path.size(); ++i) along[i] = along[i - 1] + (path[i] - path[i - 1]).norm();
  const double length = along.back();
  size_t segment = 0;  // [path[segment], path[segment + 1]] holds the sample
  double yaw = 0.0;
  for (int tau = 1; tau <= T; ++tau) {
    const double s = length * tau / T;
    while (segment + 2 < path.size() && along[segment + 1] < s) ++segment;
    Eigen::Vector2d p = path[segment];
    if (segment + 1 < path.size()) {
      const Eigen::Vector2d d = path[segment + 1] - path[segment];
      const double l = d.norm();
      if (l > 0.0) {
        p += d * std::min(1.0, (s - along[segment]) / l);
        yaw = std::atan2(d.y(), d.x());
      }
    }
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(p.x(), p.y(), 0.0);
    X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    poses.push_back(X);
  }
  return poses;
}

}  // namespace roam
