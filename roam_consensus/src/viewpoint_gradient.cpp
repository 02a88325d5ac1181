#include "roam_consensus/viewpoint_gradient.h"

#include <stdexcept>

namespace roam {

ViewpointOptimizerOptions teamViewpointOptions() {
  ViewpointOptimizerOptions o;
  o.objective.weights.xi_max = 16.0;
  o.objective.collision_weight = 1e-3;
  // xi_max = 16 m spans ~20 k cells of 0.2 m around each pose; every third cell in x
  // and y (0.6 m, ~27 samples along the kernel's radius) makes an Alg. 7 iteration ~5x
  // cheaper (bench_consensus plan_iter_ms: 21-27 ms -> ~5 ms).
  o.objective.weights.stride = 3;
  o.objective.overlap_weight = 0.0;
  return o;
}

TrajectoryGradient viewpointGradient(ViewpointOptimizer& optimizer) {
  if (optimizer.options().objective.overlap_weight != 0.0)
    throw std::invalid_argument(
        "viewpointGradient: the optimizer's overlap_weight must be 0 (team planning counts the overlap, 6.16)");
  return [&optimizer](const std::vector<Eigen::Isometry3d>& poses) {
    const TrajectoryEvaluation e = optimizer.evaluate(poses, true);
    std::vector<se3::Vector6d> g;
    g.reserve(e.poses.size());
    for (const PoseEvaluation& p : e.poses) g.push_back(p.gradient);
    return g;
  };
}

}  // namespace roam
