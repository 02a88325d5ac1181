#ifndef ROAM_ALIGNMENT_POSE_AVERAGE_H
#define ROAM_ALIGNMENT_POSE_AVERAGE_H

// The mean of a window of pose estimates and a consistency check: one detection's pose
// is off by the corner fit of that image (a tilt of a degree or two at tens of pixels);
// N detections that agree are averaged, N that disagree (a moving tag, a wrong
// detection, motion blur) give no estimate at all.

#include <Eigen/Geometry>

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

namespace roam {
namespace alignment {

/// Mean of poses on SO(3) x R^3: the rotation's Karcher (geodesic L2) mean, found by
/// the fixed-point iteration R <- R exp(mean_i log(R^T R_i)) (Hartley et al., "Rotation
/// Averaging", IJCV 2013, Alg. 1), and the translations' arithmetic mean. For poses a
/// few degrees apart this is the SE(3) mean to well below their spread. Throws
/// std::invalid_argument for an empty set.
Eigen::Isometry3d meanPose(const std::vector<Eigen::Isometry3d>& poses);

/// The largest distance of any pose from `mean`: translation [m] and rotation angle [rad].
struct PoseSpread {
  double position = 0;
  double angle = 0;
};
PoseSpread spreadAbout(const std::vector<Eigen::Isometry3d>& poses, const Eigen::Isometry3d& mean);

struct PoseAveragerOptions {
  int num_samples = 10;                  ///< N: poses averaged
  double max_position_deviation = 0.05;  ///< [m] of any pose from the mean
  double max_angle_deviation = 0.035;    ///< [rad] (2 deg) of any pose from the mean
  void validate() const;                 ///< throws std::invalid_argument naming the field
};

/// The last N poses; their mean once there are N and every one lies within the
/// deviations of it. A disagreeing pose blocks the estimate until N newer ones agree.
class PoseAverager {
 public:
  /// Throws std::invalid_argument for bad options.
  explicit PoseAverager(const PoseAveragerOptions& options);

  void add(const Eigen::Isometry3d& pose);
  void clear() { window_.clear(); }

  size_t size() const { return window_.size(); }
  bool full() const { return window_.size() == static_cast<size_t>(options_.num_samples); }
  /// Spread of the window about its mean (zeros when empty).
  PoseSpread spread() const;
  /// The mean of a full, consistent window.
  std::optional<Eigen::Isometry3d> estimate() const;
  const PoseAveragerOptions& options() const { return options_; }

 private:
  PoseAveragerOptions options_;
  std::deque<Eigen::Isometry3d> window_;
};

}  // namespace alignment
}  // namespace roam

#endif
