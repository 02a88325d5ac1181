#ifndef SSMI_PLANNER_INITIAL_TRAJECTORY_H
#define SSMI_PLANNER_INITIAL_TRAJECTORY_H

#include <Eigen/Geometry>

#include <vector>

namespace roam {

/// Alg. 4 INITPATH: T base poses X_{t+1:t+T} at equal arc-length steps L / T along a
/// path from the robot (Sec. 5.5: the frontier path, ExplorationCandidate::path), the
/// last at its end, each at z = 0 heading along the path where it lies. A path of zero
/// length gives T copies of its point heading along +x; an empty path no poses.
/// Throws std::invalid_argument unless T >= 1.
std::vector<Eigen::Isometry3d> resamplePath(const std::vector<Eigen::Vector2d>& path, int T);

}  // namespace roam

#endif
