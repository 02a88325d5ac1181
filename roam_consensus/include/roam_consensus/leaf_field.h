#ifndef ROAM_CONSENSUS_LEAF_FIELD_H
#define ROAM_CONSENSUS_LEAF_FIELD_H

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>
#include <vector>

namespace roam {

/// Finest-level voxels in the cube of an octree node at `depth` (0..16) of OctoMap's
/// 16-level trees.
inline uint64_t cubeVoxels(unsigned depth) { return uint64_t(1) << (3 * (16 - depth)); }

/// Full class log-odds vectors h = [h_1 .. h_K] (6.14; the free class is the pivot,
/// h_0 = 0, and not stored) on the leaves of an octree: sorted, disjoint cubes, each
/// the Morton code (morton.h) of its first finest voxel and its depth, with K floats in
/// the palette's class order. Pruned leaves stay whole cubes, so a map costs what its
/// tree has leaves, not what it has voxels. Consensus reads maps into fields, combines
/// fields cube by cube (forEachPiece) and writes the result back into a tree.
class LeafField {
 public:
  explicit LeafField(int num_classes = 1) : num_classes_(num_classes) {}

  int numClasses() const { return num_classes_; }
  size_t size() const { return starts_.size(); }
  uint64_t start(size_t i) const { return starts_[i]; }
  unsigned depth(size_t i) const { return depths_[i]; }
  uint64_t end(size_t i) const { return starts_[i] + cubeVoxels(depths_[i]); }
  const float* values(size_t i) const { return values_.data() + i * num_classes_; }

  /// Appends a cube after the last one (the caller keeps them sorted, disjoint and
  /// aligned) and returns its K values to fill.
  float* append(uint64_t start, unsigned depth) {
    assert(starts_.empty() || start >= end(size() - 1));
    assert(start % cubeVoxels(depth) == 0);
    starts_.push_back(start);
    depths_.push_back(static_cast<uint8_t>(depth));
    values_.resize(values_.size() + num_classes_);
    return values_.data() + values_.size() - num_classes_;
  }
  void clear() {
    starts_.clear();
    depths_.clear();
    values_.clear();
  }
  void reserve(size_t cubes) {
    starts_.reserve(cubes);
    depths_.reserve(cubes);
    values_.reserve(cubes * num_classes_);
  }
  void swap(LeafField& other) {
    std::swap(num_classes_, other.num_classes_);
    starts_.swap(other.starts_);
    depths_.swap(other.depths_);
    values_.swap(other.values_);
  }
  /// Bytes held (capacity).
  size_t memoryBytes() const {
    return starts_.capacity() * sizeof(uint64_t) + depths_.capacity() + values_.capacity() * sizeof(float);
  }

 private:
  int num_classes_;
  std::vector<uint64_t> starts_;
  std::vector<uint8_t> depths_;
  std::vector<float> values_;
};

/// Walks the union of the regions the fields cover, in Morton order, as pieces
/// [start, end) over which every field is either one cube or absent:
/// piece(start, end, covering) with covering[j] the cube of fields[j] holding the
/// piece, or -1. Aligned cubes of different fields nest or are disjoint, so a piece is
/// the finest of the cubes holding it, or a run of voxels that splits into aligned
/// cubes (forEachAlignedCube).
template <class F>
void forEachPiece(const std::vector<const LeafField*>& fields, F&& piece) {
  const size_t n = fields.size();
  std::vector<size_t> next(n, 0);
  std::vector<long> covering(n, -1);
  constexpr uint64_t kNone = std::numeric_limits<uint64_t>::max();
  uint64_t p = 0;
  while (true) {
    uint64_t end = kNone, next_start = kNone;
    bool covered = false;
    for (size_t j = 0; j < n; ++j) {
      const LeafField& f = *fields[j];
      size_t& k = next[j];
      while (k < f.size() && f.end(k) <= p) ++k;
      covering[j] = -1;
      if (k == f.size()) continue;
      if (f.start(k) <= p) {
        covering[j] = static_cast<long>(k);
        covered = true;
        end = std::min(end, f.end(k));
      } else {
        next_start = std::min(next_start, f.start(k));
      }
    }
    if (!covered) {
      if (next_start == kNone) return;
      p = next_start;
      continue;
    }
    end = std::min(end, next_start);
    piece(p, end, static_cast<const long*>(covering.data()));
    p = end;
  }
}

/// [start, end) as the fewest aligned cubes, in order: cube(start, depth).
template <class F>
void forEachAlignedCube(uint64_t start, uint64_t end, F&& cube) {
  while (start < end) {
    unsigned level = start == 0 ? 16u : std::min(16u, static_cast<unsigned>(__builtin_ctzll(start)) / 3);
    while (level > 0 && (uint64_t(1) << (3 * level)) > end - start) --level;
    cube(start, 16 - level);
    start += uint64_t(1) << (3 * level);
  }
}

}  // namespace roam

#endif
