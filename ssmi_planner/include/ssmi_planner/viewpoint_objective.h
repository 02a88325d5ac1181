#ifndef SSMI_PLANNER_VIEWPOINT_OBJECTIVE_H
#define SSMI_PLANNER_VIEWPOINT_OBJECTIVE_H

#include <vector>

#include "ssmi_planner/free_distance.h"
#include "ssmi_planner/viewpoint_information.h"
#include "ssmi_planner/viewpoint_weights.h"

namespace roam {

/// The terms of (5.12) besides the weights. Sec. 5.5's single-robot values; DESIGN §4
/// lists Ch. 6's team-planning values (gamma_c 1e-3, gamma_q 1e-2, xi_max 16 m, d_q
/// 20 m), which belong to the distributed planner, not here.
struct ViewpointObjectiveOptions {
  ViewpointWeightOptions weights;
  double collision_weight = 5e-4;  ///< gamma_c of (5.12)
  double overlap_weight = 1.0;     ///< gamma_q of (5.12)
  /// |F| of (5.11) [m], the diameter of the sensor's *applicable* field of view
  /// (Cond. 2 and the remark after it: a limited effective range). 0 keeps only the
  /// xi_max part of delta_q: the poses' neighbourhoods must not overlap. The 10 m
  /// fan's full diameter (14 m) would push T = 5 poses 32 m apart.
  double fov_diameter = 0.0;

  /// Throws std::invalid_argument for negative weights or |F|, or invalid weights.
  void validate() const;
};

/// One pose's share of (5.12).
struct PoseEvaluation {
  double information = 0.0;        ///< I~(m; z | X) = sum_V alpha_V I(m; z | V), (5.4)
  double log_free_distance = 0.0;  ///< sum_V alpha_V log d(v)
  int viewpoints = 0;              ///< |G(X)|; 0: the pose is off the viewpoint grid
  /// Gradient of f with respect to X exp(psi^) at psi = 0 (robot frame, [rho; theta]):
  /// (5.15) with I + gamma_c log d as the viewpoint value, plus the overlap term.
  se3::Vector6d gradient = se3::Vector6d::Zero();
};

struct TrajectoryEvaluation {
  double value = 0.0;        ///< f(X_{t+1:t+T}) of (5.12)
  double information = 0.0;  ///< sum over poses of I~
  double collision = 0.0;    ///< gamma_c sum over poses of sum_V alpha_V log d(v)
  double overlap = 0.0;      ///< gamma_q sum over pairs of q (5.11), subtracted in f
  std::vector<PoseEvaluation> poses;
};

/// The differentiable objective (5.12) of a trajectory for one planning step:
/// f = sum_tau [ sum_V alpha_V(X_tau) (I(V) + gamma_c log d(v))
///               - gamma_q / 2 sum_{tau' != tau} q(p_tau, p_tau') ],
/// q(p_i, p_j) = max(0, 2 delta_q - |p_i - p_j|)^2, delta_q = |F| + xi_max (5.11).
/// By Prop. 4 the interpolated information is a sum over poses, so each pose's
/// gradient comes from its own neighbourhood (Prop. 5) and the overlap pairs.
class ViewpointObjective {
 public:
  /// References the step's grid, information and free distance (valid while it runs).
  /// Throws std::invalid_argument for invalid options.
  ViewpointObjective(const ViewpointObjectiveOptions& options, const ViewpointGrid& viewpoints,
                     ViewpointInformation& information, const FreeDistance& free_distance);

  TrajectoryEvaluation evaluate(const std::vector<Eigen::Isometry3d>& poses, bool with_gradient);

  double overlapRadius() const { return options_.fov_diameter + options_.weights.xi_max; }  ///< delta_q

 private:
  ViewpointObjectiveOptions options_;
  const ViewpointGrid& viewpoints_;
  ViewpointInformation& information_;
  ViewpointWeights weights_;
  std::vector<float> log_distance_;  ///< log d(v) per cell, once per step
  std::vector<double> scores_;       ///< I(V) + gamma_c log d(v) of a neighbourhood
};

}  // namespace roam

#endif
