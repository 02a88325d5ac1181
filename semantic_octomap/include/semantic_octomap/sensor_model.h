#ifndef SEMANTIC_OCTOMAP_SENSOR_MODEL_H
#define SEMANTIC_OCTOMAP_SENSOR_MODEL_H

#include <cmath>

namespace roam {

inline float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

/// Inverse range-category sensor model, eq. (3.7), and the clamps of Alg. 1 line 12.
///
/// Eq. (3.5) adds l_i(z) - h_0 to a cell's log-odds vector. We parameterise that
/// increment directly, element by element for the occupied classes k > 0 (the free
/// element is the pivot and stays 0):
///   miss (cell observed free):        every class  += phi_minus
///   hit labelled y (end point):       every class  += phi_plus,  class y += psi_plus
/// so the model's meaning does not depend on the size of the palette. With one class
/// the occupancy log-odds then move by phi_minus and phi_plus + psi_plus, and the
/// defaults are octomap::OcTree's (hit 0.7, miss 0.4, clamps 0.1192 / 0.971).
/// phi_plus < 0 lets hits of other labels pull a misclassified class back down, so
/// clamping at clamp_max cannot make every class equally likely (Sec. 3.5.3).
struct SemanticSensorModel {
  float phi_minus = logit(0.4);
  float psi_plus = 1.0f;
  float phi_plus = logit(0.7) - 1.0f;
  /// octomap::OcTree's clamps (probabilities 0.1192 and 0.971).
  float clamp_min = logit(0.1192);
  float clamp_max = logit(0.971);
  /// Prior occupancy of unknown space and of a new voxel (h_0), spread uniformly
  /// over the palette's occupied classes.
  double prior_occupancy = 0.5;

  float priorLogOdds() const { return logit(prior_occupancy); }
  /// Throws std::invalid_argument with a message naming the bad field.
  void validate() const;
};

}  // namespace roam

#endif
