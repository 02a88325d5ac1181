#include "roam_sim/voxel_shapes.h"

namespace roam {
namespace sim {

namespace {

/// Visits the centres of the voxels in the bounding box [lo, hi] of a solid.
template <typename F>
void forVoxelCentres(const VoxelWorld& world, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, F f) {
  const Eigen::Vector3i a = world.voxelIndex(lo), b = world.voxelIndex(hi);
  for (int z = a.z(); z <= b.z(); ++z)
    for (int y = a.y(); y <= b.y(); ++y)
      for (int x = a.x(); x <= b.x(); ++x) f(world.voxelCentre(Eigen::Vector3i(x, y, z)));
}

}  // namespace

void fillCylinderZ(VoxelWorld& world, const Eigen::Vector2d& centre_xy, double radius, double z_lo, double z_hi,
                   uint16_t class_id) {
  const Eigen::Vector3d lo(centre_xy.x() - radius, centre_xy.y() - radius, z_lo);
  const Eigen::Vector3d hi(centre_xy.x() + radius, centre_xy.y() + radius, z_hi);
  forVoxelCentres(world, lo, hi, [&](const Eigen::Vector3d& c) {
    if (c.z() >= z_lo && c.z() <= z_hi && (c.head<2>() - centre_xy).squaredNorm() <= radius * radius)
      world.setVoxel(c, class_id);
  });
}

void fillSphere(VoxelWorld& world, const Eigen::Vector3d& centre, double radius, uint16_t class_id) {
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
  forVoxelCentres(world, centre - r, centre + r, [&](const Eigen::Vector3d& c) {
    if ((c - centre).squaredNorm() <= radius * radius) world.setVoxel(c, class_id);
  });
}

}  // namespace sim
}  // namespace roam
