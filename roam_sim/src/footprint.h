#ifndef ROAM_SIM_FOOTPRINT_H
#define ROAM_SIM_FOOTPRINT_H

#include "roam_sim/voxel_world.h"

#include <algorithm>
#include <cstdint>

namespace roam {
namespace sim {

/// An axis-aligned footprint on the ground, used by the procedural worlds to keep
/// objects apart and off the free space robots need.
struct Rect {
  double x0, y0, x1, y1;
  bool overlaps(const Rect& o, double clearance) const {
    return x0 < o.x1 + clearance && o.x0 < x1 + clearance && y0 < o.y1 + clearance && o.y0 < y1 + clearance;
  }
  double cx() const { return (x0 + x1) / 2; }
  double cy() const { return (y0 + y1) / 2; }
};

inline Rect centred(double cx, double cy, double half_x, double half_y) {
  return {cx - half_x, cy - half_y, cx + half_x, cy + half_y};
}

/// fillBox from two opposite corners given in any order.
inline void fillCorners(VoxelWorld& w, double x0, double y0, double z0, double x1, double y1, double z1, uint16_t c) {
  w.fillBox(Eigen::Vector3d(std::min(x0, x1), std::min(y0, y1), std::min(z0, z1)),
            Eigen::Vector3d(std::max(x0, x1), std::max(y0, y1), std::max(z0, z1)), c);
}

}  // namespace sim
}  // namespace roam

#endif
