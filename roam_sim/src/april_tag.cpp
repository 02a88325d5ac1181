#include "roam_sim/april_tag.h"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace roam {
namespace sim {

AprilTagPlacement::AprilTagPlacement(int id, double size, const Eigen::Isometry3d& world_T_tag, uint16_t class_id)
    : id_(id), size_(size), world_T_tag_(world_T_tag), tag_T_world_(world_T_tag.inverse()), class_id_(class_id) {
  if (!std::isfinite(size) || size <= 0) throw std::invalid_argument("AprilTagPlacement: size must be positive");
  if (class_id == 0) throw std::invalid_argument("AprilTagPlacement: class 0 is free space, not a tag");

  const std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> family(tag36h11_create(),
                                                                                 tag36h11_destroy);
  if (id < 0 || static_cast<uint32_t>(id) >= family->ncodes)
    throw std::invalid_argument("AprilTagPlacement: tag36h11 has ids 0.." + std::to_string(family->ncodes - 1) +
                                ", got " + std::to_string(id));
  // tag36h11 has its white margin outside the black border (reversed_border false);
  // the layout below draws exactly that case.
  if (family->reversed_border) throw std::logic_error("AprilTagPlacement: tag36h11 is expected to have a normal border");

  pattern_width_ = family->total_width;
  border_width_ = family->width_at_border;
  // Everything starts white (the margin); the black border is the ring of cells just
  // inside the margin; inside it every data cell is black unless its code bit is set.
  cells_.assign(pattern_width_ * pattern_width_, 1);
  const int border_start = (pattern_width_ - border_width_) / 2;
  for (int row = border_start; row < border_start + border_width_; ++row)
    for (int col = border_start; col < border_start + border_width_; ++col) cells_[row * pattern_width_ + col] = 0;
  // Bit i of the code, counted from the most significant of nbits, sits at
  // (bit_x[i], bit_y[i]) measured from the black border's outer corner.
  const uint64_t code = family->codes[id];
  for (uint32_t i = 0; i < family->nbits; ++i) {
    if ((code >> (family->nbits - 1 - i)) & 1u) {
      const int row = border_start + static_cast<int>(family->bit_y[i]);
      const int col = border_start + static_cast<int>(family->bit_x[i]);
      cells_[row * pattern_width_ + col] = 1;
    }
  }
}

std::optional<TagHit> AprilTagPlacement::intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                                   double max_range) const {
  const Eigen::Vector3d o = tag_T_world_ * origin;
  const Eigen::Vector3d d = tag_T_world_.linear() * direction;
  // The printed face looks along -z: a visible ray travels towards +z from z < 0.
  if (!(d.z() > 0) || !(o.z() < 0)) return std::nullopt;
  const double t = -o.z() / d.z();
  if (t > max_range) return std::nullopt;

  const double cell = size_ / border_width_;
  const double half = 0.5 * pattern_width_;
  const double col = (o.x() + t * d.x()) / cell + half;
  const double row = (o.y() + t * d.y()) / cell + half;
  if (!(col >= 0 && col < pattern_width_ && row >= 0 && row < pattern_width_)) return std::nullopt;

  TagHit hit;
  hit.range = t;
  hit.white = cellIsWhite(static_cast<int>(row), static_cast<int>(col));
  hit.normal = -world_T_tag_.linear().col(2);
  return hit;
}

}  // namespace sim
}  // namespace roam
