#ifndef ROAM_ALIGNMENT_TAG_DETECTOR_H
#define ROAM_ALIGNMENT_TAG_DETECTOR_H

// AprilTag detection (libapriltag) and the camera-tag pose of each detection: the
// measurement behind the world-frame alignment of Sec. 6.6.3, where "the estimated SE(3)
// transformation between the RGB sensor frame of a robot and the detected tag" defines
// the robot's world frame.

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

#include "roam_alignment/grey_image.h"

namespace roam {
namespace alignment {

/// Pinhole intrinsics in the sensor_msgs/CameraInfo convention (pixel centres at
/// integer coordinates), of a rectified image.
struct PinholeIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  /// Positive finite focal lengths and a finite principal point.
  bool valid() const;
};

struct TagDetectorOptions {
  std::string family = "tag36h11";  ///< any of knownTagFamilies()
  /// Bit errors the decoder corrects. 0 refuses every damaged code: a false id would
  /// put the robot's world frame on the wrong tag.
  int max_hamming = 0;
  /// Quad search on an image this many times smaller (edges are refined at full size).
  double quad_decimate = 1.0;
  int threads = 1;
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// One decoded tag. The tag frame is libapriltag's: origin at the centre, x right and
/// y down the printed pattern, z into the tag (roam_sim's AprilTagPlacement frame).
struct TagDetection {
  int id = -1;
  int hamming = 0;               ///< bits corrected
  double decision_margin = 0;    ///< libapriltag's decoding confidence
  double pose_error = 0;         ///< object-space error of estimate_tag_pose [m^2]
  Eigen::Isometry3d camera_T_tag = Eigen::Isometry3d::Identity();
};

/// The family names the installed libapriltag provides, e.g. "tag36h11".
std::vector<std::string> knownTagFamilies();

/// libapriltag's detector for one tag family. Not thread-safe: one per image stream.
class TagDetector {
 public:
  /// Throws std::invalid_argument for bad options (e.g. an unknown family).
  explicit TagDetector(const TagDetectorOptions& options);
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  const TagDetectorOptions& options() const { return options_; }

  /// Every tag of the family in `image` with its pose for tags of edge `tag_size` [m]
  /// (the black border's outer edge). Throws std::invalid_argument for an image whose
  /// pixels do not match its size, invalid intrinsics or a non-positive tag size.
  std::vector<TagDetection> detect(const GreyImage& image, const PinholeIntrinsics& intrinsics, double tag_size);

 private:
  struct Impl;
  TagDetectorOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace alignment
}  // namespace roam

#endif
