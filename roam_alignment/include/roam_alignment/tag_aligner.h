#ifndef ROAM_ALIGNMENT_TAG_ALIGNER_H
#define ROAM_ALIGNMENT_TAG_ALIGNER_H

// One robot's world-frame alignment (Sec. 6.6.3), ROS-free: the configured tag found in
// each image, each sighting turned into a world -> odom estimate, N consistent ones
// averaged. roam/AprilTagAligner is the thin ROS adapter around it.

#include <Eigen/Geometry>

#include <optional>
#include <vector>

#include "roam_alignment/grey_image.h"
#include "roam_alignment/pose_average.h"
#include "roam_alignment/tag_detector.h"

namespace roam {
namespace alignment {

struct TagAlignerOptions {
  TagDetectorOptions detector;
  int tag_id = 0;        ///< the tag that defines the world
  double tag_size = 0.3; ///< [m] its black border's outer edge
  /// Its pose in the world (uprightTagPose); identity: the tag frame is the world.
  Eigen::Isometry3d world_T_tag = Eigen::Isometry3d::Identity();
  PoseAveragerOptions averaging;
  void validate() const;  ///< throws std::invalid_argument naming the field
};

/// What one image did to the alignment.
struct AlignmentStep {
  enum Outcome {
    kNoTag,         ///< the configured tag is not in the image
    kCollecting,    ///< seen; fewer than N sightings so far
    kInconsistent,  ///< N sightings, but they disagree beyond the deviations
    kAligned,       ///< N consistent sightings: world_T_odom is set
  };
  Outcome outcome = kNoTag;
  std::vector<int> other_ids;  ///< tags of the family seen that are not the configured one
  int copies = 0;              ///< sightings of the configured id (more than 1: none is used)
  std::optional<TagDetection> detection;  ///< the one sighting of the configured tag
  size_t samples = 0;          ///< sightings in the averaging window
  PoseSpread spread;           ///< of the window's world -> odom estimates
};

class TagAligner {
 public:
  /// Throws std::invalid_argument for bad options.
  explicit TagAligner(const TagAlignerOptions& options);

  /// The configured tag in `image` (if any), without changing the alignment.
  AlignmentStep find(const GreyImage& image, const PinholeIntrinsics& intrinsics);
  /// Adds the sighting of `step` (outcome other than kNoTag) with the camera's pose in
  /// odom at the image's stamp; fills in the step's outcome, samples and spread.
  void add(AlignmentStep& step, const Eigen::Isometry3d& odom_T_camera);

  /// The averaged world -> odom, once aligned; kept until reset().
  const std::optional<Eigen::Isometry3d>& worldTOdom() const { return world_T_odom_; }
  /// Discards the estimate and every sighting: N new ones are collected.
  void reset();

  const TagAlignerOptions& options() const { return options_; }

 private:
  TagAlignerOptions options_;
  TagDetector detector_;
  PoseAverager averager_;
  std::optional<Eigen::Isometry3d> world_T_odom_;
};

}  // namespace alignment
}  // namespace roam

#endif
