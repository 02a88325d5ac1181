#ifndef SEMANTIC_OCTOMAP_KEYFRAME_GATE_H
#define SEMANTIC_OCTOMAP_KEYFRAME_GATE_H

#include <Eigen/Geometry>

#include <optional>

namespace roam {

struct KeyframeGateOptions {
  /// [m] a cloud is integrated once its sensor moved this far from the last integrated one,
  double min_translation = 0.0;
  /// [rad] or turned this far. Both 0: every cloud is integrated.
  double min_rotation = 0.0;
  /// Throws std::invalid_argument whose message starts with the bad option's name.
  void validate() const;
  bool enabled() const { return min_translation > 0.0 || min_rotation > 0.0; }
};

/// Which clouds the mapper integrates: those taken from a sensor pose far enough from
/// the last one integrated (a keyframe). Alg. 1 multiplies the inverse observation
/// models of every frame as if they were independent; clouds from the same pose repeat
/// the same rays and the same range noise, so a robot standing still would keep moving
/// its surface voxels (hits and misses of the same noisy returns) without learning
/// anything, and send those changes to the team every round.
class KeyframeGate {
 public:
  explicit KeyframeGate(const KeyframeGateOptions& options = KeyframeGateOptions());

  /// Whether a cloud taken at `sensor_to_world` is a keyframe; if so it becomes the
  /// reference of the next ones. Always true when the gate is not enabled() or for the
  /// first cloud.
  bool accept(const Eigen::Isometry3d& sensor_to_world);
  /// The next cloud is a keyframe whatever its pose (after the map was replaced).
  void reset() { last_.reset(); }
  const KeyframeGateOptions& options() const { return options_; }

 private:
  KeyframeGateOptions options_;
  std::optional<Eigen::Isometry3d> last_;
};

}  // namespace roam

#endif
