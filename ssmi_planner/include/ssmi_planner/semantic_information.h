#ifndef SSMI_PLANNER_SEMANTIC_INFORMATION_H
#define SSMI_PLANNER_SEMANTIC_INFORMATION_H

#include <cstdint>
#include <vector>

#include "semantic_octomap/semantic_model.h"
#include "ssmi_planner/srle_ray.h"

namespace roam {

/// A log-odds increment l(z) - h_0 of eq. (3.5): `all` added to every occupied class,
/// `extra` more to class `class_id` (0: none, a miss).
struct LogOddsIncrement {
  double all = 0.0;
  uint16_t class_id = 0;
  double extra = 0.0;

  static LogOddsIncrement miss(const SemanticModel& m) { return {m.phi_minus, 0, 0.0}; }
  static LogOddsIncrement hit(const SemanticModel& m, uint16_t y) { return {m.phi_plus, y, m.psi_plus}; }
};

/// f(phi, h) of Prop. 2 = KL(sigma(phi + h) || sigma(h)): the information a cell with
/// log-odds h gains from an update phi (DESIGN §5: the softmax runs over the classes
/// of one cell). Works on the compressed form, the classes in `others` sharing it evenly.
double logRatio(const LogOddsIncrement& phi, const SemanticLogOdds& h, int num_classes);

/// SSMI of one ray in closed form over its SRLE runs, Prop. 3 with the recursions
/// (4.11) and Theta as derived in Appendix C (eq. C.3-C.5: the elements before the
/// hit inside a run are observed free, f(phi- - chi_0, chi)). O(Q) per class; the
/// classes no run stores are summed at once. Keeps per-cell terms between calls, per
/// thread. Throws std::invalid_argument for a cell that stores more than
/// SemanticModel::kMaxStoredClasses classes.
double rayInformation(const SrleRay& ray, const SemanticModel& model);

/// The same by Prop. 2, element by element with the full (K+1)-vectors of the
/// classes `palette_ids` (the reference for tests; O(N K^2)).
double rayInformationPerElement(const SrleRay& ray, const SemanticModel& model,
                                const std::vector<uint16_t>& palette_ids);

/// The FSMI-style baseline: the mutual information of the same ray about binary
/// occupancy, i.e. the map seen with one class (each run's occupancy log-odds) and
/// the one-class increments of `sensor` (hit logit p_hit, miss logit p_miss).
double binaryRayInformation(const SrleRay& ray, const SemanticSensorModel& sensor);

}  // namespace roam

#endif
