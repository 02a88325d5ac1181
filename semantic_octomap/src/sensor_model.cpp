#include "semantic_octomap/sensor_model.h"

#include <stdexcept>
#include <string>

namespace roam {

void SemanticSensorModel::validate() const {
  auto finite = [](const char* name, double v) {
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string("SemanticSensorModel: ") + name + " is not finite");
  };
  finite("phi_minus", phi_minus);
  finite("phi_plus", phi_plus);
  finite("psi_plus", psi_plus);
  finite("clamp_min", clamp_min);
  finite("clamp_max", clamp_max);
  if (!(clamp_min < clamp_max))
    throw std::invalid_argument("SemanticSensorModel: clamp_min must be below clamp_max");
  if (!(prior_occupancy > 0.0 && prior_occupancy < 1.0))
    throw std::invalid_argument("SemanticSensorModel: prior_occupancy must lie in (0, 1)");
  if (!(phi_minus < 0.0f))
    throw std::invalid_argument("SemanticSensorModel: phi_minus must be negative (a miss lowers occupancy)");
  if (!(phi_plus + psi_plus > 0.0f))
    throw std::invalid_argument("SemanticSensorModel: phi_plus + psi_plus must be positive");
  if (!(psi_plus > 0.0f))
    throw std::invalid_argument("SemanticSensorModel: psi_plus must be positive");
}

}  // namespace roam
