#ifndef SEMANTIC_OCTOMAP_SEMANTIC_MODEL_H
#define SEMANTIC_OCTOMAP_SEMANTIC_MODEL_H

#include "semantic_octomap/sensor_model.h"

namespace roam {

/// What a semantic update needs beyond the node itself: the palette size K, the
/// number K_s of classes a node stores (Alg. 1), the clamps, and the increments of
/// eq. (3.5), l_i(z) - h_0, element by element for the occupied classes (the free
/// element is the pivot and stays 0):
///   miss:                every class += phi_minus
///   hit labelled y:      every class += phi_plus, class y += psi_plus as well
/// With h_0,k = logit(p0) - log K (the prior spread evenly), the inverse model of
/// SemanticSensorModel gives
///   phi_minus = logit(p_miss) - logit(p0)
///   phi_plus  = logit(p_hit) - logit(p0) + log((1 - c) K / (K - 1))
///   psi_plus  = log(c (K - 1) / (1 - c))                   (K = 1: phi_plus = logit(p_hit) - logit(p0), psi_plus = 0)
/// so a first hit on a new voxel raises its occupancy by exactly logit(p_hit) -
/// logit(p0), for any K, and a miss lowers it by logit(p0) - logit(p_miss).
struct SemanticModel {
  static constexpr int kMaxStoredClasses = 8;

  int num_classes = 1;         ///< K: occupied classes in the palette
  int num_stored_classes = 3;  ///< K_s: classes kept explicitly per node, 1..8
  float phi_minus = 0.0f, phi_plus = 0.0f, psi_plus = 0.0f;
  float clamp_min = 0.0f, clamp_max = 0.0f;

  /// Throws std::invalid_argument for bad sizes, a bad sensor model, or a
  /// label_confidence not above 1/K (a label must say more than a guess).
  static SemanticModel make(const SemanticSensorModel& sensor, int num_classes, int num_stored_classes);
};

}  // namespace roam

#endif
