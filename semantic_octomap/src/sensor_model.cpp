#include "semantic_octomap/sensor_model.h"

#include <stdexcept>
#include <string>

namespace roam {

void SemanticSensorModel::validate() const {
  auto probability = [](const char* name, double p, double lo, double hi) {
    if (!(p > lo && p < hi))
      throw std::invalid_argument(std::string("SemanticSensorModel: ") + name + " must lie in (" + std::to_string(lo) +
                                  ", " + std::to_string(hi) + ")");
  };
  probability("prob_hit", prob_hit, 0.5, 1.0);
  probability("prob_miss", prob_miss, 0.0, 0.5);
  probability("label_confidence", label_confidence, 0.0, 1.0);
  probability("prior_occupancy", prior_occupancy, 0.0, 1.0);
  if (!std::isfinite(clamp_min) || !std::isfinite(clamp_max) || !(clamp_min < clamp_max))
    throw std::invalid_argument("SemanticSensorModel: clamp_min must be finite and below clamp_max");
}

}  // namespace roam
