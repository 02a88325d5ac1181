#include "ssmi_planner/viewpoint_optimizer.h"

#include <cmath>
#include <stdexcept>

namespace roam {

ViewpointOptimizer::ViewpointOptimizer(const ViewpointOptimizerOptions& options)
    : options_(options), information_(options.information) {
  if (options.max_iterations < 0 || !(options.step_size > 0.0) || !(options.min_improvement >= 0.0) ||
      !(options.max_step > 0.0) || options.max_halvings < 0)
    throw std::invalid_argument(
        "ViewpointOptimizer: max_iterations, min_improvement and max_halvings must not be negative, step_size and "
        "max_step must be positive");
  options.objective.validate();  // before the first planning step
}

void ViewpointOptimizer::prepare(const SemanticOcTree& tree, const OccupancyGrid2D& grid) {
  objective_.reset();
  // Alg. 4 line 2: the free distance of every cell, once per planning step.
  free_distance_ = std::make_unique<FreeDistance>(
      options_.information.mode == ViewpointMode::kExp2d
          ? FreeDistance::planar(grid)
          : FreeDistance::volumetric(tree, grid, options_.information.band,
                                     options_.information.base_T_sensor.translation().z()));
  viewpoints_ = std::make_unique<ViewpointGrid>(grid, *free_distance_, options_.information.num_orientations);
  information_.beginStep(tree, grid, *viewpoints_);  // line 1 on the first call
  objective_ = std::make_unique<ViewpointObjective>(options_.objective, *viewpoints_, information_, *free_distance_);
}

ViewpointObjective& ViewpointOptimizer::objective() {
  if (!objective_) throw std::logic_error("ViewpointOptimizer: no prepared planning step");
  return *objective_;
}

TrajectoryEvaluation ViewpointOptimizer::evaluate(const std::vector<Eigen::Isometry3d>& poses, bool with_gradient) {
  return objective().evaluate(poses, with_gradient);
}

ViewpointOptimization ViewpointOptimizer::optimize(const std::vector<Eigen::Isometry3d>& initial) {
  ViewpointObjective& f = objective();
  const se3::Vector6d& gamma = options_.objective.weights.gamma;
  ViewpointOptimization result;
  result.poses = initial;
  result.evaluation = f.evaluate(result.poses, true);
  result.objective.push_back(result.evaluation.value);
  std::vector<se3::Vector6d> steps(initial.size());
  std::vector<Eigen::Isometry3d> candidate(initial.size());
  while (result.iterations < options_.max_iterations) {  // TERMINATE: n_max
    // GRADASCENT: X <- X exp(l psi^) per pose, each step no longer than max_step.
    for (size_t i = 0; i < steps.size(); ++i) {
      steps[i] = options_.step_size * result.evaluation.poses[i].gradient;
      const double length = std::sqrt(steps[i].dot(gamma.cwiseProduct(steps[i])));
      if (length > options_.max_step) steps[i] *= options_.max_step / length;
    }
    bool improved = false;
    TrajectoryEvaluation next;
    for (int halving = 0; halving <= options_.max_halvings && !improved; ++halving) {
      const double scale = std::ldexp(1.0, -halving);
      for (size_t i = 0; i < steps.size(); ++i) {
        candidate[i] = result.poses[i] * se3::expSE3(scale * steps[i]);
        int x, y;
        const Eigen::Vector3d p = candidate[i].translation();
        if (!viewpoints_->cellOf(p.x(), p.y(), x, y) || !viewpoints_->valid(x, y)) candidate[i] = result.poses[i];
      }
      next = f.evaluate(candidate, true);
      improved = next.value > result.evaluation.value;
    }
    if (!improved) break;
    const double gain = next.value - result.evaluation.value;
    const double before = std::fabs(result.evaluation.value);
    result.poses = candidate;
    result.evaluation = std::move(next);
    result.objective.push_back(result.evaluation.value);
    ++result.iterations;
    if (gain < options_.min_improvement * before) break;  // TERMINATE: below 0.1%
  }
  return result;
}

void ViewpointOptimizer::invalidate(const Eigen::AlignedBox3d& region) {
  objective_.reset();
  information_.invalidate(region);
}

void ViewpointOptimizer::invalidateAll() {
  objective_.reset();
  information_.invalidateAll();
}

const ViewpointGrid& ViewpointOptimizer::viewpoints() const {
  if (!viewpoints_ || !objective_) throw std::logic_error("ViewpointOptimizer: no prepared planning step");
  return *viewpoints_;
}

const FreeDistance& ViewpointOptimizer::freeDistance() const {
  if (!free_distance_ || !objective_) throw std::logic_error("ViewpointOptimizer: no prepared planning step");
  return *free_distance_;
}

}  // namespace roam
