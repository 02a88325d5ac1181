#ifndef ROAM_CONSENSUS_PLANNING_MODE_H
#define ROAM_CONSENSUS_PLANNING_MODE_H

#include <string>

#include "roam_consensus/team_plan_consensus.h"

namespace roam {

/// The team-planning variants compared in Sec. 6.6.2.
enum class PlanningMode {
  kCollaborative,  ///< Alg. 7 as it stands (Table 6.1)
  kEgocentric,     ///< eps_p = gamma_q = 0: each robot optimises its own row alone
  kFrontier,       ///< k_p = 0: every robot executes its initial frontier path (line 1)
};
/// "collaborative" | "egocentric" | "frontier"; throws std::invalid_argument.
PlanningMode planningModeFromString(const std::string& name);

/// `options` with what `mode` switches off (Sec. 6.6.2); collaborative leaves it as is.
TeamPlanOptions withPlanningMode(TeamPlanOptions options, PlanningMode mode);

}  // namespace roam

#endif
