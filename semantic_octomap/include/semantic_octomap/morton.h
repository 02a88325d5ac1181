#ifndef SEMANTIC_OCTOMAP_MORTON_H
#define SEMANTIC_OCTOMAP_MORTON_H

// OcTreeKey.h is not self-contained: it needs <cstdint>, <cstddef> and <vector> first.
#include <cstddef>
#include <cstdint>
#include <vector>
#include <octomap/OcTreeKey.h>

#include <cstdint>

namespace roam {

/// Morton (Z-order) code of an octree key, bit-interleaved so that bits 3L..3L+2 are
/// OctoMap's child index at level L (octomap::computeChildIdx: x | y << 1 | z << 2).
/// Sorting keys by it visits the tree depth-first, which lets a batch of voxel
/// updates descend the tree once instead of once per voxel.
inline uint64_t spreadBits3(uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

inline uint64_t compactBits3(uint64_t v) {
  v &= 0x1249249249249249ULL;
  v = (v ^ (v >> 2)) & 0x10c30c30c30c30c3ULL;
  v = (v ^ (v >> 4)) & 0x100f00f00f00f00fULL;
  v = (v ^ (v >> 8)) & 0x1f0000ff0000ffULL;
  v = (v ^ (v >> 16)) & 0x1f00000000ffffULL;
  v = (v ^ (v >> 32)) & 0x1fffffULL;
  return v;
}

inline uint64_t mortonCode(const octomap::OcTreeKey& key) {
  return spreadBits3(key.k[0]) | spreadBits3(key.k[1]) << 1 | spreadBits3(key.k[2]) << 2;
}

inline octomap::OcTreeKey keyFromMorton(uint64_t code) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(compactBits3(code)),
                            static_cast<octomap::key_type>(compactBits3(code >> 1)),
                            static_cast<octomap::key_type>(compactBits3(code >> 2)));
}

}  // namespace roam

#endif
