#include "semantic_octomap/semantic_model.h"

#include <stdexcept>
#include <string>

namespace roam {

void SemanticModel::validate() const {
  sensor.validate();
  if (num_classes < 1 || num_classes > 65535)
    throw std::invalid_argument("SemanticModel: the palette must hold 1..65535 classes, got " +
                                std::to_string(num_classes));
  if (num_stored_classes < 1 || num_stored_classes > kMaxStoredClasses)
    throw std::invalid_argument("SemanticModel: num_stored_classes (K_s) must be 1.." +
                                std::to_string(kMaxStoredClasses) + ", got " +
                                std::to_string(num_stored_classes));
}

}  // namespace roam
