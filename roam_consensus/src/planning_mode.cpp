#include "roam_consensus/planning_mode.h"

#include <stdexcept>

namespace roam {

PlanningMode planningModeFromString(const std::string& name) {
  if (name == "collaborative") return PlanningMode::kCollaborative;
  if (name == "egocentric") return PlanningMode::kEgocentric;
  if (name == "frontier") return PlanningMode::kFrontier;
  throw std::invalid_argument("planning mode '" + name + "': expected collaborative, egocentric or frontier");
}

TeamPlanOptions withPlanningMode(TeamPlanOptions options, PlanningMode mode) {
  switch (mode) {
    case PlanningMode::kCollaborative:
      break;
    case PlanningMode::kEgocentric:
      // Sec. 6.6.2: no consensus step (Alg. 7 line 5) and no overlap penalty (6.16).
      options.consensus_step = 0.0;
      options.overlap_weight = 0.0;
      break;
    case PlanningMode::kFrontier:
      options.iterations = 0;  // line 1's plan is executed as it is
      break;
  }
  return options;
}

}  // namespace roam
