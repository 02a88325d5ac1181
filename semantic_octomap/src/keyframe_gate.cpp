#include "semantic_octomap/keyframe_gate.h"

#include <cmath>
#include <stdexcept>

namespace roam {

void KeyframeGateOptions::validate() const {
  if (!(min_translation >= 0.0 && std::isfinite(min_translation)))
    throw std::invalid_argument("min_translation must be a finite distance >= 0 [m]");
  if (!(min_rotation >= 0.0 && min_rotation <= M_PI))
    throw std::invalid_argument("min_rotation must be an angle in [0, pi] [rad]");
}

KeyframeGate::KeyframeGate(const KeyframeGateOptions& options) : options_(options) { options_.validate(); }

bool KeyframeGate::accept(const Eigen::Isometry3d& sensor_to_world) {
  if (options_.enabled() && last_) {
    const Eigen::Isometry3d motion = last_->inverse() * sensor_to_world;
    const double translation = motion.translation().norm();
    const double rotation = Eigen::AngleAxisd(motion.linear()).angle();
    const bool moved = options_.min_translation > 0.0 && translation >= options_.min_translation;
    const bool turned = options_.min_rotation > 0.0 && rotation >= options_.min_rotation;
    if (!moved && !turned) return false;
  }
  last_ = sensor_to_world;
  return true;
}

}  // namespace roam
