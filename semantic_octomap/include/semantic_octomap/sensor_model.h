#ifndef SEMANTIC_OCTOMAP_SENSOR_MODEL_H
#define SEMANTIC_OCTOMAP_SENSOR_MODEL_H

#include <cmath>

namespace roam {

inline float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

/// The inverse range-category sensor model of eq. (3.7), given as probabilities:
/// a cell a ray passes is occupied with prob_miss; the cell at its end point is
/// occupied with prob_hit, and then of the observed class with label_confidence
/// (the rest spread evenly over the other classes). SemanticModel turns these into
/// the log-odds increments phi-, phi+, psi+ of eq. (3.5) for a palette of K classes.
/// The defaults are octomap::OcTree's (hit 0.7, miss 0.4, clamps 0.1192 / 0.971):
/// with one class the semantic map is an OcTree.
struct SemanticSensorModel {
  double prob_hit = 0.7;
  double prob_miss = 0.4;
  double label_confidence = 0.8;
  /// Log-odds limits of every class element (Alg. 1 line 12).
  float clamp_min = logit(0.1192);
  float clamp_max = logit(0.971);
  /// Occupancy of unknown space and of a new voxel (h_0), spread evenly over the
  /// palette's occupied classes.
  double prior_occupancy = 0.5;

  float priorLogOdds() const { return logit(prior_occupancy); }
  /// Throws std::invalid_argument with a message naming the bad field.
  void validate() const;
};

}  // namespace roam

#endif
