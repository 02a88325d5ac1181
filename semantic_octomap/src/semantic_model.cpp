#include "semantic_octomap/semantic_model.h"

#include <stdexcept>
#include <string>

namespace roam {

SemanticModel SemanticModel::make(const SemanticSensorModel& sensor, int num_classes, int num_stored_classes) {
  sensor.validate();
  if (num_classes < 1 || num_classes > 65535)
    throw std::invalid_argument("SemanticModel: the palette must hold 1..65535 classes, got " +
                                std::to_string(num_classes));
  if (num_stored_classes < 1 || num_stored_classes > kMaxStoredClasses)
    throw std::invalid_argument("SemanticModel: num_stored_classes (K_s) must be 1.." +
                                std::to_string(kMaxStoredClasses) + ", got " + std::to_string(num_stored_classes));
  const double K = num_classes, c = sensor.label_confidence;
  if (num_classes > 1 && !(c > 1.0 / K))
    throw std::invalid_argument("SemanticModel: label_confidence " + std::to_string(c) + " must exceed 1/K = " +
                                std::to_string(1.0 / K));
  SemanticModel m;
  m.num_classes = num_classes;
  m.num_stored_classes = num_stored_classes;
  const double prior = std::log(sensor.prior_occupancy / (1.0 - sensor.prior_occupancy));
  const double hit = std::log(sensor.prob_hit / (1.0 - sensor.prob_hit)) - prior;
  m.phi_minus = static_cast<float>(std::log(sensor.prob_miss / (1.0 - sensor.prob_miss)) - prior);
  m.phi_plus = static_cast<float>(num_classes == 1 ? hit : hit + std::log((1.0 - c) * K / (K - 1.0)));
  m.psi_plus = static_cast<float>(num_classes == 1 ? 0.0 : std::log(c * (K - 1.0) / (1.0 - c)));
  m.clamp_min = sensor.clamp_min;
  m.clamp_max = sensor.clamp_max;
  return m;
}

}  // namespace roam
