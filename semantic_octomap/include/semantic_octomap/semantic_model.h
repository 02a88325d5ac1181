#ifndef SEMANTIC_OCTOMAP_SEMANTIC_MODEL_H
#define SEMANTIC_OCTOMAP_SEMANTIC_MODEL_H

#include "semantic_octomap/sensor_model.h"

namespace roam {

/// What a semantic update needs to know beyond the node itself: the sensor model,
/// the palette size K and the number K_s of classes a node stores (Alg. 1).
struct SemanticModel {
  static constexpr int kMaxStoredClasses = 8;

  SemanticSensorModel sensor;
  int num_classes = 1;         ///< K: occupied classes in the palette
  int num_stored_classes = 3;  ///< K_s: classes kept explicitly per node, 1..8

  /// Throws std::invalid_argument.
  void validate() const;
};

}  // namespace roam

#endif
