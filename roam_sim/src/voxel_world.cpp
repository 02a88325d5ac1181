#include "roam_sim/voxel_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roam {
namespace sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Axis of the smallest of three values (ties go to the lower axis).
inline int argMin(const double t[3]) {
  if (t[0] <= t[1]) return t[0] <= t[2] ? 0 : 2;
  return t[1] <= t[2] ? 1 : 2;
}

/// Normal of the face entered when stepping along `axis` with sign `step`; a ray that
/// starts inside a solid has entered no face, so it gets the direction reversed.
inline Eigen::Vector3d entryNormal(int axis, const int step[3], const Eigen::Vector3d& d) {
  if (axis < 0) return -d;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[axis] = -step[axis];
  return n;
}

}  // namespace

VoxelWorld::VoxelWorld(const Eigen::Vector3d& min_corner, const Eigen::Vector3d& max_corner, double resolution)
    : resolution_(resolution), min_corner_(min_corner) {
  if (!(resolution > 0.0)) throw std::invalid_argument("VoxelWorld: resolution must be positive");
  if (!(max_corner.array() > min_corner.array()).all()) throw std::invalid_argument("VoxelWorld: empty bounds");
  for (int i = 0; i < 3; ++i) {
    // The small tolerance keeps an exact multiple of the resolution from gaining a brick.
    const double voxels = std::ceil((max_corner[i] - min_corner[i]) / resolution - 1e-9);
    bricks_[i] = std::max(1, static_cast<int>(std::ceil(voxels / kBrickSize)));
    voxels_[i] = bricks_[i] * kBrickSize;
  }
  cells_.assign(static_cast<std::size_t>(bricks_.x()) * bricks_.y() * bricks_.z(), kEmpty);
}

Eigen::Vector3d VoxelWorld::maxCorner() const { return min_corner_ + resolution_ * voxels_.cast<double>(); }

Eigen::Vector3i VoxelWorld::voxelIndex(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d q = (p - min_corner_) / resolution_;
  return Eigen::Vector3i(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())),
                         static_cast<int>(std::floor(q.z())));
}

Eigen::Vector3d VoxelWorld::voxelCentre(const Eigen::Vector3i& v) const {
  return min_corner_ + resolution_ * (v.cast<double>() + Eigen::Vector3d::Constant(0.5));
}

uint16_t VoxelWorld::classAtIndex(const Eigen::Vector3i& v) const {
  if ((v.array() < 0).any() || (v.array() >= voxels_.array()).any()) return 0;
  const uint32_t c = cells_[brickCell(v.x() / kBrickSize, v.y() / kBrickSize, v.z() / kBrickSize)];
  return brickVoxel(c, v.x() % kBrickSize, v.y() % kBrickSize, v.z() % kBrickSize);
}

uint16_t VoxelWorld::classAt(const Eigen::Vector3d& p) const { return classAtIndex(voxelIndex(p)); }

void VoxelWorld::setVoxel(const Eigen::Vector3d& p, uint16_t class_id) {
  const Eigen::Vector3i v = voxelIndex(p);
  if ((v.array() < 0).any() || (v.array() >= voxels_.array()).any()) return;
  setIndex(v, class_id);
}

uint32_t VoxelWorld::makeDense(std::size_t cell) {
  const uint32_t old = cells_[cell];
  uint32_t index;
  if (free_dense_.empty()) {
    index = static_cast<uint32_t>(dense_.size());
    dense_.emplace_back();
  } else {
    index = free_dense_.back();
    free_dense_.pop_back();
  }
  Dense& d = dense_[index];
  const uint16_t fill = old == kEmpty ? 0 : static_cast<uint16_t>(old & 0xFFFFu);
  d.voxels.fill(fill);
  d.solid = fill ? kBrickVoxels : 0;
  cells_[cell] = index;
  return index;
}

void VoxelWorld::setWholeBrick(std::size_t cell, uint16_t class_id) {
  const uint32_t old = cells_[cell];
  if (old == kEmpty) {
  } else if (old & kUniform) {
    solid_voxels_ -= kBrickVoxels;
  } else {
    solid_voxels_ -= dense_[old].solid;
    free_dense_.push_back(old);
  }
  cells_[cell] = class_id ? (kUniform | class_id) : kEmpty;
  if (class_id) solid_voxels_ += kBrickVoxels;
}

void VoxelWorld::setIndex(const Eigen::Vector3i& v, uint16_t class_id) {
  const std::size_t cell = brickCell(v.x() / kBrickSize, v.y() / kBrickSize, v.z() / kBrickSize);
  uint32_t c = cells_[cell];
  if (c == kEmpty ? class_id == 0 : ((c & kUniform) && (c & 0xFFFFu) == class_id)) return;
  if (c == kEmpty || (c & kUniform)) c = makeDense(cell);
  Dense& d = dense_[c];
  uint16_t& voxel = d.voxels[voxelInBrick(v.x() % kBrickSize, v.y() % kBrickSize, v.z() % kBrickSize)];
  const int delta = (class_id != 0) - (voxel != 0);
  voxel = class_id;
  d.solid += delta;
  solid_voxels_ += delta;
  if (d.solid == 0) setWholeBrick(cell, 0);
}

void VoxelWorld::fillBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, uint16_t class_id) {
  // Voxel i's centre is min + (i + 0.5) res, so the centres inside [lo, hi] are i in [a, b].
  Eigen::Vector3i a, b;
  for (int i = 0; i < 3; ++i) {
    a[i] = std::max(0, static_cast<int>(std::ceil((lo[i] - min_corner_[i]) / resolution_ - 0.5)));
    b[i] = std::min(voxels_[i] - 1, static_cast<int>(std::floor((hi[i] - min_corner_[i]) / resolution_ - 0.5)));
    if (a[i] > b[i]) return;
  }
  const Eigen::Vector3i ba = a / kBrickSize, bb = b / kBrickSize;
  for (int bz = ba.z(); bz <= bb.z(); ++bz)
    for (int by = ba.y(); by <= bb.y(); ++by)
      for (int bx = ba.x(); bx <= bb.x(); ++bx) {
        const Eigen::Vector3i base(bx * kBrickSize, by * kBrickSize, bz * kBrickSize);
        const Eigen::Vector3i lo_v = a.cwiseMax(base);
        const Eigen::Vector3i hi_v = b.cwiseMin(base + Eigen::Vector3i::Constant(kBrickSize - 1));
        if (lo_v == base && hi_v == base + Eigen::Vector3i::Constant(kBrickSize - 1)) {
          // A fully covered brick becomes uniform (or empty) without touching voxels.
          setWholeBrick(brickCell(bx, by, bz), class_id);
          continue;
        }
        for (int z = lo_v.z(); z <= hi_v.z(); ++z)
          for (int y = lo_v.y(); y <= hi_v.y(); ++y)
            for (int x = lo_v.x(); x <= hi_v.x(); ++x) setIndex(Eigen::Vector3i(x, y, z), class_id);
      }
}

void VoxelWorld::compact() {
  for (std::size_t cell = 0; cell < cells_.size(); ++cell) {
    const uint32_t c = cells_[cell];
    if (c == kEmpty || (c & kUniform) || dense_[c].solid != kBrickVoxels) continue;
    const DenseBrick& v = dense_[c].voxels;
    if (std::all_of(v.begin(), v.end(), [&](uint16_t x) { return x == v[0]; })) setWholeBrick(cell, v[0]);
  }
  // Repack the remaining dense bricks: building a world leaves released slots and
  // vector growth slack that would otherwise stay allocated for the world's lifetime.
  std::vector<Dense> packed;
  packed.reserve(denseBrickCount());
  for (uint32_t& c : cells_) {
    if (c == kEmpty || (c & kUniform)) continue;
    packed.push_back(dense_[c]);
    c = static_cast<uint32_t>(packed.size() - 1);
  }
  dense_.swap(packed);
  free_dense_ = std::vector<uint32_t>();
}

std::map<uint16_t, std::size_t> VoxelWorld::classCounts() const {
  std::map<uint16_t, std::size_t> counts;
  for (const uint32_t c : cells_) {
    if (c == kEmpty) continue;
    if (c & kUniform) {
      counts[static_cast<uint16_t>(c & 0xFFFFu)] += kBrickVoxels;
      continue;
    }
    for (const uint16_t v : dense_[c].voxels)
      if (v) ++counts[v];
  }
  return counts;
}

bool VoxelWorld::castInBrick(uint32_t c, const Eigen::Vector3i& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                             double t0, int entry_axis, RayHit& hit) const {
  const DenseBrick& voxels = dense_[c].voxels;
  const Eigen::Vector3d p = o + t0 * d;
  int v[3], step[3];
  double t_max[3], t_delta[3];
  for (int i = 0; i < 3; ++i) {
    const int lo = b[i] * kBrickSize;
    // Clamping puts a start point that rounding moved across the brick face back inside.
    v[i] = std::min(lo + kBrickSize - 1, std::max(lo, static_cast<int>(std::floor(p[i]))));
    step[i] = d[i] > 0 ? 1 : (d[i] < 0 ? -1 : 0);
    t_max[i] = step[i] ? ((v[i] + (step[i] > 0)) - o[i]) / d[i] : kInf;
    t_delta[i] = step[i] ? 1.0 / std::abs(d[i]) : kInf;
    v[i] -= lo;  // local to the brick from here on
  }
  double t = t0;
  int axis = entry_axis;
  for (;;) {
    const uint16_t cls = voxels[voxelInBrick(v[0], v[1], v[2])];
    if (cls) {
      hit.range = t;
      hit.class_id = cls;
      hit.normal = entryNormal(axis, step, d);
      return true;
    }
    axis = argMin(t_max);
    v[axis] += step[axis];
    if (v[axis] < 0 || v[axis] >= kBrickSize) return false;
    t = t_max[axis];
    t_max[axis] += t_delta[axis];
  }
}

RayHit VoxelWorld::castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range) const {
  // Everything below is in voxel units: o is the origin in voxel coordinates and t the
  // distance along the unit direction divided by the resolution.
  const Eigen::Vector3d o = (origin - min_corner_) / resolution_;
  const Eigen::Vector3d& d = direction;
  double t_enter = 0.0, t_exit = max_range / resolution_;
  int entry_axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (o[i] < 0.0 || o[i] >= voxels_[i]) return RayHit();
      continue;
    }
    double t1 = -o[i] / d[i], t2 = (voxels_[i] - o[i]) / d[i];
    if (t1 > t2) std::swap(t1, t2);
    if (t1 > t_enter) {
      t_enter = t1;
      entry_axis = i;
    }
    t_exit = std::min(t_exit, t2);
  }
  if (t_enter > t_exit) return RayHit();

  const Eigen::Vector3d p = o + t_enter * d;
  int b[3], step[3];
  double t_max[3], t_delta[3];
  for (int i = 0; i < 3; ++i) {
    b[i] = std::min(bricks_[i] - 1, std::max(0, static_cast<int>(std::floor(p[i] / kBrickSize))));
    step[i] = d[i] > 0 ? 1 : (d[i] < 0 ? -1 : 0);
    t_max[i] = step[i] ? ((b[i] + (step[i] > 0)) * kBrickSize - o[i]) / d[i] : kInf;
    t_delta[i] = step[i] ? kBrickSize / std::abs(d[i]) : kInf;
  }
  double t = t_enter;
  int axis = entry_axis;
  RayHit hit;
  for (;;) {
    const uint32_t c = cells_[brickCell(b[0], b[1], b[2])];
    if (c != kEmpty) {
      bool found = false;
      if (c & kUniform) {
        hit.range = t;
        hit.class_id = static_cast<uint16_t>(c & 0xFFFFu);
        hit.normal = entryNormal(axis, step, d);
        found = true;
      } else {
        found = castInBrick(c, Eigen::Vector3i(b[0], b[1], b[2]), o, d, t, axis, hit);
      }
      if (found) {
        if (hit.range > t_exit) return RayHit();
        hit.range *= resolution_;
        return hit;
      }
    }
    axis = argMin(t_max);
    t = t_max[axis];
    if (t > t_exit) return RayHit();
    b[axis] += step[axis];
    if (b[axis] < 0 || b[axis] >= bricks_[axis]) return RayHit();
    t_max[axis] += t_delta[axis];
  }
}

}  // namespace sim
}  // namespace roam
