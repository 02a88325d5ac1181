#ifndef ROAM_CONSENSUS_VIEWPOINT_GRADIENT_H
#define ROAM_CONSENSUS_VIEWPOINT_GRADIENT_H

#include "roam_consensus/team_plan_consensus.h"
#include "ssmi_planner/viewpoint_optimizer.h"

namespace roam {

/// The viewpoint objective of Ch. 5 with the team-planning values of Table 6.1:
/// xi_max = 16 m, gamma_c = 1e-3, and no overlap term inside one trajectory (the
/// overlap of (6.16), own pairs included, is TeamPlanConsensus's, with d_q and gamma_q);
/// neighbourhoods on every third cell of the viewpoint grid (0.6 m), for speed.
ViewpointOptimizerOptions teamViewpointOptions();

/// Alg. 7 lines 8-10 from the viewpoint objective: the robot-frame gradient of f
/// (5.12 without its overlap term, gradient 5.15) of each pose on the optimizer's
/// prepared step (ViewpointOptimizer::prepare on this robot's map; the optimizer must
/// outlive the returned function and keep its step while it is used). Throws
/// std::invalid_argument unless the optimizer's overlap_weight is 0 (TeamPlanConsensus
/// counts the overlap).
TrajectoryGradient viewpointGradient(ViewpointOptimizer& optimizer);

}  // namespace roam

#endif
