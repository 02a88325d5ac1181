#ifndef ROAM_SIM_TEST_BOX_ROOM_WORLD_H
#define ROAM_SIM_TEST_BOX_ROOM_WORLD_H

// An analytic World for the camera tests: the inside of an axis-aligned room whose six
// faces carry their own classes, plus solid axis-aligned boxes standing in it. Ray
// casting is exact (slab intersection), so rendered depth can be checked against
// closed-form distances without any voxel rounding.

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "roam_sim/world.h"

namespace roam {
namespace sim {
namespace test {

enum BoxRoomClass : uint16_t { kFloor = 1, kCeiling = 2, kWallXMin = 3, kWallXMax = 4, kWallYMin = 5, kWallYMax = 6, kBox = 7 };

struct SolidBox {
  Eigen::Vector3d min, max;
  uint16_t class_id = kBox;
};

class BoxRoomWorld : public World {
 public:
  BoxRoomWorld(const Eigen::Vector3d& min, const Eigen::Vector3d& max, std::vector<SolidBox> boxes = {})
      : min_(min), max_(max), boxes_(std::move(boxes)) {}

  RayHit castRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range) const override {
    RayHit best;
    // The room's inside: the exit through the nearest face the ray heads for.
    for (int axis = 0; axis < 3; ++axis) {
      if (d[axis] == 0) continue;
      const bool towards_max = d[axis] > 0;
      const double t = ((towards_max ? max_[axis] : min_[axis]) - o[axis]) / d[axis];
      if (t >= 0 && t <= max_range && t < best.range) {
        best.range = t;
        best.class_id = roomClass(axis, towards_max);
        best.normal = Eigen::Vector3d::Zero();
        best.normal[axis] = towards_max ? -1 : 1;
      }
    }
    for (const SolidBox& box : boxes_) {
      double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
      int near_axis = -1;
      for (int axis = 0; axis < 3; ++axis) {
        if (d[axis] == 0) {
          if (o[axis] < box.min[axis] || o[axis] > box.max[axis]) t_far = -1;
          continue;
        }
        double t0 = (box.min[axis] - o[axis]) / d[axis], t1 = (box.max[axis] - o[axis]) / d[axis];
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > t_near) {
          t_near = t0;
          near_axis = axis;
        }
        t_far = std::min(t_far, t1);
      }
      if (near_axis >= 0 && t_near <= t_far && t_near >= 0 && t_near <= max_range && t_near < best.range) {
        best.range = t_near;
        best.class_id = box.class_id;
        best.normal = Eigen::Vector3d::Zero();
        best.normal[near_axis] = d[near_axis] > 0 ? -1 : 1;
      }
    }
    return best;
  }

  uint16_t classAt(const Eigen::Vector3d& p) const override {
    for (const SolidBox& box : boxes_)
      if ((p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all()) return box.class_id;
    for (int axis = 0; axis < 3; ++axis) {
      if (p[axis] < min_[axis]) return roomClass(axis, false);
      if (p[axis] > max_[axis]) return roomClass(axis, true);
    }
    return 0;
  }

 private:
  static uint16_t roomClass(int axis, bool max_side) {
    static const uint16_t classes[3][2] = {{kWallXMin, kWallXMax}, {kWallYMin, kWallYMax}, {kFloor, kCeiling}};
    return classes[axis][max_side ? 1 : 0];
  }

  Eigen::Vector3d min_, max_;
  std::vector<SolidBox> boxes_;
};

}  // namespace test
}  // namespace sim
}  // namespace roam

#endif
