#ifndef ROAM_SIM_VOXEL_WORLD_H
#define ROAM_SIM_VOXEL_WORLD_H

#include "roam_sim/world.h"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

namespace roam {
namespace sim {

/// A bounded box of labelled solid voxels (class 0 = free) at a fine resolution.
///
/// Storage is two-level because worlds at 0.05 m are mostly air or large uniform solids:
/// the box is tiled by bricks of kBrickSize^3 voxels; an empty brick stores nothing, a
/// brick filled by one class stores only that class, and only bricks with detail hold a
/// dense voxel array. Ray casting walks the bricks with a 3-D DDA (Amanatides & Woo),
/// skipping empty bricks in one step and stopping at the entry face of a uniform one,
/// and only walks voxels inside dense bricks.
///
/// Voxel (i, j, k) covers min_corner + res * [i, i+1) x [j, j+1) x [k, k+1); a point on
/// a voxel boundary belongs to the voxel above it.
///
/// Const methods never modify state, so any number of threads may read at once; writes
/// (setVoxel, fillBox) must not run concurrently with anything else.
class VoxelWorld : public World {
 public:
  static constexpr int kBrickSize = 8;  ///< voxels per brick edge

  /// The box [min_corner, max_corner] rounded outwards to whole bricks (max_corner moves).
  VoxelWorld(const Eigen::Vector3d& min_corner, const Eigen::Vector3d& max_corner, double resolution = 0.05);
  VoxelWorld(VoxelWorld&&) = default;
  VoxelWorld& operator=(VoxelWorld&&) = default;

  RayHit castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range) const override;
  uint16_t classAt(const Eigen::Vector3d& p) const override;

  /// Sets the voxel containing p (ignored outside the bounds); class 0 clears it.
  void setVoxel(const Eigen::Vector3d& p, uint16_t class_id);
  /// Sets every voxel whose centre lies in the closed box [lo, hi] (clipped to the bounds).
  void fillBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, uint16_t class_id);
  /// Turns dense bricks filled by one class into uniform ones (frees memory and speeds up
  /// ray casting) and releases unused storage; worth calling once a world is built.
  void compact();

  double resolution() const { return resolution_; }
  const Eigen::Vector3d& minCorner() const { return min_corner_; }
  Eigen::Vector3d maxCorner() const;
  /// Voxels per axis (a multiple of kBrickSize).
  Eigen::Vector3i size() const { return voxels_; }
  /// Number of solid (class != 0) voxels.
  std::size_t solidVoxelCount() const { return solid_voxels_; }
  /// Solid voxels per class id (from the bricks, without visiting empty space).
  std::map<uint16_t, std::size_t> classCounts() const;
  /// Bricks that hold a dense voxel array (1 KiB each).
  std::size_t denseBrickCount() const { return dense_.size() - free_dense_.size(); }
  /// Bytes held by the brick table and the dense bricks.
  std::size_t memoryBytes() const {
    return cells_.capacity() * sizeof(uint32_t) + dense_.capacity() * sizeof(Dense) +
           free_dense_.capacity() * sizeof(uint32_t);
  }

  /// Voxel index containing p (may be outside [0, size())).
  Eigen::Vector3i voxelIndex(const Eigen::Vector3d& p) const;
  /// Class of voxel index v; 0 outside the bounds.
  uint16_t classAtIndex(const Eigen::Vector3i& v) const;
  /// Centre of voxel index v.
  Eigen::Vector3d voxelCentre(const Eigen::Vector3i& v) const;

 private:
  static constexpr int kBrickVoxels = kBrickSize * kBrickSize * kBrickSize;
  using DenseBrick = std::array<uint16_t, kBrickVoxels>;

  // A brick cell: kEmpty, kUniform | class id, or the index of a dense brick.
  static constexpr uint32_t kEmpty = 0xFFFFFFFFu;
  static constexpr uint32_t kUniform = 0x80000000u;

  std::size_t brickCell(int bx, int by, int bz) const {
    return (static_cast<std::size_t>(bz) * bricks_.y() + by) * bricks_.x() + bx;
  }
  static int voxelInBrick(int x, int y, int z) { return (z * kBrickSize + y) * kBrickSize + x; }
  /// Class of voxel (x, y, z) local to the brick in cell c.
  uint16_t brickVoxel(uint32_t c, int x, int y, int z) const {
    if (c == kEmpty) return 0;
    if (c & kUniform) return static_cast<uint16_t>(c & 0xFFFFu);
    return dense_[c].voxels[voxelInBrick(x, y, z)];
  }
  /// Sets one voxel by index (must be inside the bounds).
  void setIndex(const Eigen::Vector3i& v, uint16_t class_id);
  /// Replaces cell `cell` by a uniform / empty value, releasing its dense array if any.
  void setWholeBrick(std::size_t cell, uint16_t class_id);
  /// Turns the uniform or empty cell `cell` into a dense brick with the same contents.
  uint32_t makeDense(std::size_t cell);
  /// Walks the voxels of dense brick `c` at brick index b from t0 to t1 (voxel units).
  bool castInBrick(uint32_t c, const Eigen::Vector3i& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0,
                   int entry_axis, RayHit& hit) const;

  struct Dense {
    DenseBrick voxels;
    int solid = 0;  // number of non-zero voxels, to release the brick when it empties
  };

  double resolution_;
  Eigen::Vector3d min_corner_;
  Eigen::Vector3i voxels_;
  Eigen::Vector3i bricks_;
  std::vector<uint32_t> cells_;
  std::vector<Dense> dense_;
  std::vector<uint32_t> free_dense_;  // released dense slots, reused before growing dense_
  std::size_t solid_voxels_ = 0;
};

}  // namespace sim
}  // namespace roam

#endif
