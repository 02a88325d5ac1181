#ifndef ROAM_SIM_WORLD_H
#define ROAM_SIM_WORLD_H

#include <Eigen/Core>

#include <cstdint>
#include <limits>

namespace roam {
namespace sim {

/// Where a ray first meets the world.
struct RayHit {
  double range = std::numeric_limits<double>::infinity();  ///< [m] along the unit direction
  uint16_t class_id = 0;                                    ///< semantic class of the surface; 0: no hit
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();         ///< unit normal of the face entered (for shading)

  bool hit() const { return class_id != 0; }
};

/// Ground truth the simulator renders from: a labelled solid world in the `world`
/// frame (z up, REP 103). Implementations must be safe to query from several threads.
class World {
 public:
  virtual ~World() = default;
  /// First surface along origin + t * direction (direction unit length) for t in
  /// [0, max_range]; a miss returns RayHit() (class 0, infinite range).
  virtual RayHit castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range) const = 0;
  /// Class of the solid at p; 0 where p is free space.
  virtual uint16_t classAt(const Eigen::Vector3d& p) const = 0;
};

}  // namespace sim
}  // namespace roam

#endif
