#ifndef ROAM_CONSENSUS_FOV_OVERLAP_H
#define ROAM_CONSENSUS_FOV_OVERLAP_H

#include <vector>

#include "roam_consensus/team_plan.h"

namespace roam {

/// The field-of-view overlap part of robot i's local objective (6.16):
///   -gamma_q sum_tau sum_j sum_tau' [1 - d_ij d_tau tau'][1 - d_ij / 2] q(X_{i,tau}, X_{j,tau'}),
///   q(X, Y) = max(0, 2 d_q - |p_X - p_Y|)^2,
/// i.e. every pair of robot i's own poses once and every pair of one of its poses with
/// another robot's pose once. With `gradient` (resized to the plan's poses, robot by
/// robot) its gradient with respect to every pose of the plan in the robot frame
/// [rho; theta] (X exp(psi^) moves p by R rho), for the own poses and the others'
/// alike (Alg. 7 lines 11-16). Alg. 7 line 15 prints half of it, c_tot =
/// gamma_q c_disp max(0, 2 d_q / |dp| - 1); d/dp of (6.16) has the factor 2 of the
/// square, which this keeps (checked against finite differences).
double fovOverlap(const TeamPlan& plan, int self, double d_q, double gamma_q, std::vector<se3::Vector6d>* gradient);

}  // namespace roam

#endif
