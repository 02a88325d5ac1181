#ifndef SSMI_PLANNER_VIEWPOINT_OPTIMIZER_H
#define SSMI_PLANNER_VIEWPOINT_OPTIMIZER_H

#include <memory>
#include <vector>

#include "ssmi_planner/free_distance.h"
#include "ssmi_planner/initial_trajectory.h"
#include "ssmi_planner/viewpoint_objective.h"

namespace roam {

/// Alg. 4 with the single-robot parameters of Sec. 5.5 (xi_max 2 and Gamma in
/// ViewpointWeightOptions, gamma_c 5e-4 and gamma_q 1 in ViewpointObjectiveOptions).
struct ViewpointOptimizerOptions {
  ViewpointInformationOptions information;
  ViewpointObjectiveOptions objective;
  int max_iterations = 50;  ///< n_max
  double step_size = 10.0;  ///< l of (5.5): X <- X exp(l psi^)
  /// TERMINATE: an accepted step improving f by less than this fraction (0.1%).
  double min_improvement = 1e-3;
  /// [m, metric of Gamma] The longest step of one pose per iteration. Not in the
  /// dissertation: l psi with psi in nats per metre moves a pose by metres to hundreds
  /// of metres, far beyond the neighbourhood (xi_max) the gradient describes; capped,
  /// each pose moves along its gradient by at most a quarter of xi_max.
  double max_step = 0.5;
  /// A step that does not raise f is halved up to this many times before Alg. 4 ends.
  int max_halvings = 4;
};

struct ViewpointOptimization {
  std::vector<Eigen::Isometry3d> poses;  ///< X_{t+1:t+T}, base poses in the map frame
  std::vector<double> objective;         ///< f after k = 0 (the initial poses) .. iterations steps
  int iterations = 0;                    ///< accepted gradient steps
  TrajectoryEvaluation evaluation;       ///< of the returned poses
};

/// Occlusion- and collision-aware active mapping by gradient ascent (Alg. 4): every
/// pose of a trajectory climbs its own share of (5.12) (Prop. 4) by
/// X <- X exp(l psi^), psi the robot-frame gradient (5.15), until n_max steps or an
/// improvement below 0.1%. A pose never steps off the viewpoint grid (onto a cell
/// that is not free), and a step that lowers f is halved. Planar start poses stay
/// planar: on the viewpoint grid's plane the gradient has no z, roll or pitch part.
///
/// Use: construct once (keeps the precomputed rays and the per-viewpoint information
/// cache across planning steps); report map changes with invalidate(); per planning
/// step optimize(tree, grid, resamplePath(frontier_path, T)). Not thread-safe.
class ViewpointOptimizer {
 public:
  /// Throws std::invalid_argument for bad options.
  explicit ViewpointOptimizer(const ViewpointOptimizerOptions& options = {});

  const ViewpointOptimizerOptions& options() const { return options_; }

  /// Alg. 4 lines 1-2 for a planning step: rays (first call), the free distance d
  /// (2-D or 3-D by the mode), the viewpoint grid on `grid` (projected from `tree`).
  /// The tree must stay unchanged until the step's last optimize() / evaluate().
  void prepare(const SemanticOcTree& tree, const OccupancyGrid2D& grid);
  /// Alg. 4 lines 3-8 from `initial` on the prepared step; throws std::logic_error
  /// without one.
  ViewpointOptimization optimize(const std::vector<Eigen::Isometry3d>& initial);
  ViewpointOptimization optimize(const SemanticOcTree& tree, const OccupancyGrid2D& grid,
                                 const std::vector<Eigen::Isometry3d>& initial) {
    prepare(tree, grid);
    return optimize(initial);
  }
  /// f (5.12) and its gradients at `poses` on the prepared step.
  TrajectoryEvaluation evaluate(const std::vector<Eigen::Isometry3d>& poses, bool with_gradient = true);

  /// The map changed inside `region` / entirely (ViewpointInformation); ends the step.
  void invalidate(const Eigen::AlignedBox3d& region);
  void invalidateAll();

  /// The prepared step's viewpoint grid, free distance and information (for display
  /// and diagnostics); throw std::logic_error without a step.
  const ViewpointGrid& viewpoints() const;
  const FreeDistance& freeDistance() const;
  ViewpointInformation& information() { return information_; }

 private:
  ViewpointObjective& objective();

  ViewpointOptimizerOptions options_;
  ViewpointInformation information_;
  std::unique_ptr<FreeDistance> free_distance_;
  std::unique_ptr<ViewpointGrid> viewpoints_;
  std::unique_ptr<ViewpointObjective> objective_;
};

}  // namespace roam

#endif
