#include "roam_sim/octomap_world.h"

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <octomap/OcTreeStamped.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace roam {
namespace sim {

namespace {

template <typename Tree>
VoxelWorld toWorld(const Tree& tree, const HeightClassRules& rules, double resolution) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(it.getSize() / 2);
    lo = lo.cwiseMin(c - h);
    hi = hi.cwiseMax(c + h);
  }
  if (!(lo.array() <= hi.array()).all()) throw std::runtime_error("OctoMap world has no occupied leaf");
  const double res = resolution > 0 ? resolution : tree.getResolution();
  VoxelWorld world(lo, hi, res);
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    const double h = it.getSize() / 2;
    // Indices of the voxel centres inside the leaf (centre i: min + (i + 0.5) res).
    const Eigen::Vector3d a = ((c.array() - h - world.minCorner().array()) / res - 0.5).ceil();
    const Eigen::Vector3d b = ((c.array() + h - world.minCorner().array()) / res - 0.5).floor();
    for (int z = static_cast<int>(a.z()); z <= b.z(); ++z)
      for (int y = static_cast<int>(a.y()); y <= b.y(); ++y)
        for (int x = static_cast<int>(a.x()); x <= b.x(); ++x) {
          const Eigen::Vector3d v = world.voxelCentre(Eigen::Vector3i(x, y, z));
          world.setVoxel(v, rules.classify(v.z(), lo.z(), hi.z()));
        }
    if (world.classAt(c) == 0) world.setVoxel(c, rules.classify(world.voxelCentre(world.voxelIndex(c)).z(), lo.z(), hi.z()));
  }
  world.compact();
  return world;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

VoxelWorld loadOctomapWorld(const std::string& path, const HeightClassRules& rules, double resolution) {
  if (endsWith(path, ".bt")) {
    octomap::OcTree tree(0.1);
    if (!tree.readBinary(path)) throw std::runtime_error("cannot read OctoMap file " + path);
    return toWorld(tree, rules, resolution);
  }
  std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(path));
  if (!tree) throw std::runtime_error("cannot read OctoMap file " + path);
  if (auto* t = dynamic_cast<const octomap::OcTree*>(tree.get())) return toWorld(*t, rules, resolution);
  if (auto* t = dynamic_cast<const octomap::ColorOcTree*>(tree.get())) return toWorld(*t, rules, resolution);
  if (auto* t = dynamic_cast<const octomap::OcTreeStamped*>(tree.get())) return toWorld(*t, rules, resolution);
  throw std::runtime_error("OctoMap file " + path + " holds an unsupported tree type " + tree->getTreeType());
}

}  // namespace sim
}  // namespace roam
