#ifndef ROAM_SIM_APRIL_TAG_H
#define ROAM_SIM_APRIL_TAG_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <vector>

namespace roam {
namespace sim {

/// Where a ray meets a tag's printed face.
struct TagHit {
  double range = 0;                                  ///< [m] along the unit ray direction
  bool white = false;                                ///< colour of the pattern cell hit
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< world frame, out of the printed face
};

/// An AprilTag of family tag36h11 printed on a flat square and placed in the world.
///
/// The tag frame is libapriltag's own, so that estimate_tag_pose() on a rendered image
/// returns camera_T_tag for this very frame: origin at the tag centre, x to the right
/// and y down the printed pattern (as apriltag_to_image() draws it), z into the tag.
/// The printed face is therefore the side facing -z; from behind, the tag is invisible
/// (tags hang on surfaces, which hide their backs anyway).
///
/// `size` is the outer edge of the black border, which is what AprilTag calls the tag
/// size and what estimate_tag_pose() takes. The white margin of the family
/// (total_width cells instead of width_at_border) is printed around it, as on a real
/// tag, because the detector needs contrast outside the black border.
class AprilTagPlacement {
 public:
  /// Throws std::invalid_argument for an id the family does not have, a non-positive
  /// size, or class 0 (the free class: the label image would call the tag free space).
  AprilTagPlacement(int id, double size, const Eigen::Isometry3d& world_T_tag, uint16_t class_id);

  int id() const { return id_; }
  double size() const { return size_; }
  const Eigen::Isometry3d& worldTTag() const { return world_T_tag_; }
  /// What the segmentation calls the tag's pixels, normally the class of the surface
  /// it hangs on.
  uint16_t classId() const { return class_id_; }

  /// The printed pattern, total_width x total_width cells, row 0 at the top (tag -y).
  int patternWidth() const { return pattern_width_; }
  /// Cells across the black border's outer edge (`size` spans this many cells).
  int borderWidth() const { return border_width_; }
  bool cellIsWhite(int row, int col) const { return cells_[row * pattern_width_ + col] != 0; }

  /// The printed face hit by origin + t * direction (world frame, direction unit length)
  /// for t in (0, max_range]; nullopt when the ray misses it or arrives from behind.
  std::optional<TagHit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                  double max_range) const;

 private:
  int id_;
  double size_;
  Eigen::Isometry3d world_T_tag_;
  Eigen::Isometry3d tag_T_world_;  // kept so every ray does not invert the pose again
  uint16_t class_id_;
  int pattern_width_ = 0;
  int border_width_ = 0;
  std::vector<uint8_t> cells_;  // row-major, 1 = white
};

/// How far (m) a tag may lie behind the first world surface along a ray and still
/// show: a tag placed flush on a wall must not flicker with the wall's rounding.
constexpr double kTagFlushTolerance = 1e-3;

}  // namespace sim
}  // namespace roam

#endif
