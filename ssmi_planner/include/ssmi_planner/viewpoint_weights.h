#ifndef SSMI_PLANNER_VIEWPOINT_WEIGHTS_H
#define SSMI_PLANNER_VIEWPOINT_WEIGHTS_H

#include <vector>

#include "ssmi_planner/se3.h"
#include "ssmi_planner/viewpoint_grid.h"

namespace roam {

struct ViewpointWeightOptions {
  /// xi_max of (5.14): radius of a pose's neighbourhood in the metric of Gamma (Sec. 5.5: 2).
  double xi_max = 2.0;
  /// diag(Gamma) of (5.14) for xi = [rho; theta] (translation first, se3.h). Sec. 5.5's
  /// SE(2) diag(1, 1, 0.1) on (x, y, yaw) is its (rho_x, rho_y, theta_z) part; z weighs
  /// like x and y, roll and pitch like yaw: DESIGN's diag(1, 1, 1, 0.1, 0.1, 0.1).
  se3::Vector6d gamma = (se3::Vector6d() << 1.0, 1.0, 1.0, 0.1, 0.1, 0.1).finished();
  /// The neighbourhood G(X) takes every stride-th cell of the viewpoint grid in x and y
  /// (those whose world cell indices are multiples of it, so the subset does not move
  /// with the grid's extent): a coarser viewpoint grid of stride x resolution. The
  /// weights are normalised over G(X) (5.13), so they stay a partition of one. 1: every
  /// cell (Ch. 5); Ch. 6's xi_max = 16 m spans ~20 k cells at 0.2 m, where 3 costs a
  /// ninth and still samples the 16 m kernel every 0.6 m (teamViewpointOptions).
  int stride = 1;

  /// Throws std::invalid_argument unless xi_max > 0, Gamma is positive and stride >= 1.
  void validate() const;
};

/// A viewpoint of the neighbourhood G(X) of a pose X (Cond. 1) with its unnormalised
/// weight w = 1 + cos(delta(xi_XV)) of (5.13) and the gradient of w with respect to a
/// perturbation psi in the robot frame, X exp(psi^), at psi = 0.
struct NeighbourViewpoint {
  int x, y, r;
  double weight;
  se3::Vector6d gradient;
};

/// A normalised weight alpha_V(X) of (5.13) and its gradient (same perturbation).
struct WeightedViewpoint {
  int x, y, r;
  double alpha;
  se3::Vector6d gradient;
};

/// The weights (5.13)-(5.14) that interpolate viewpoint values at a pose:
/// delta = (pi / xi_max) sqrt(xi^T Gamma xi), xi = log(X^-1 V)^v, and
/// alpha_V = upsilon(delta)(1 + cos delta) / sum_U upsilon(delta_U)(1 + cos delta_U),
/// upsilon = 1 for delta <= pi (Gamma inside the root, as in Ch. 6's pose distance;
/// the printed (5.14) lost it). At delta = pi both 1 + cos and its derivative vanish,
/// so alpha is differentiable where viewpoints enter or leave the neighbourhood.
///
/// Gradient (App. E's chain rule, with the derivative of the log done right): for a
/// body-frame perturbation, log(exp(-psi^) X^-1 V) = xi - J_l^-1(xi) psi + O(psi^2)
/// (BCH, se3.h), so grad w = (pi / xi_max)^2 (sin delta / delta) J_l^-T(xi) Gamma xi.
/// (5.15) as printed carries J_R^T(xi_X) J_R^T(-xi_XV) in place of J_l^-T(xi_XV) =
/// J_R^-T(-xi_XV); finite differences of (5.13) agree with the form used here only.
class ViewpointWeights {
 public:
  /// Throws std::invalid_argument for invalid options.
  explicit ViewpointWeights(const ViewpointWeightOptions& options);

  const ViewpointWeightOptions& options() const { return options_; }

  /// The viewpoints of `grid` with delta <= pi, their weights and (when asked) their
  /// gradients. The returned buffer is reused by the next call.
  const std::vector<NeighbourViewpoint>& neighbourhood(const Eigen::Isometry3d& X, const ViewpointGrid& grid,
                                                       bool with_gradient);

  /// alpha_V(X) of (5.13), a convex combination, with gradients.
  std::vector<WeightedViewpoint> weights(const Eigen::Isometry3d& X, const ViewpointGrid& grid);

  /// delta(xi_XV) of (5.14).
  double distance(const Eigen::Isometry3d& X, const Eigen::Isometry3d& V) const;

 private:
  ViewpointWeightOptions options_;
  std::vector<NeighbourViewpoint> neighbours_;
};

}  // namespace roam

#endif
