#include "ssmi_planner/srle_ray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

namespace roam {
namespace {

/// Finds the deepest node covering a key, starting from the deepest ancestor it
/// shares with the previous lookup: consecutive cubes along a ray are neighbours, so
/// most lookups descend only a few levels.
class LeafFinder {
 public:
  explicit LeafFinder(const SemanticOcTree& tree) : tree_(tree), max_depth_(tree.getTreeDepth()) {
    path_[0] = tree.getRoot();
  }
  /// The node, or nullptr in unknown space; `depth` is that of the node or unknown cube.
  const SemanticOcTreeNode* find(const octomap::OcTreeKey& key, unsigned& depth) {
    if (path_[0] == nullptr) {
      depth = 0;
      return nullptr;
    }
    // Depth of the deepest cube holding both this key and the previous one.
    unsigned differing = 0;
    for (int a = 0; a < 3; ++a) differing |= static_cast<unsigned>(key.k[a] ^ last_.k[a]);
    const unsigned common = max_depth_ - (differing ? 32 - __builtin_clz(differing) : 0);
    depth = std::min(common, last_depth_);
    const SemanticOcTreeNode* node = path_[depth];
    last_ = key;
    while (depth < max_depth_) {
      const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(max_depth_ - 1 - depth));
      if (!tree_.nodeChildExists(node, pos)) {
        last_depth_ = depth;
        // A leaf (no children at all), or an inner node whose child cube is unknown.
        if (!tree_.nodeHasChildren(node)) return node;
        ++depth;
        return nullptr;
      }
      node = tree_.getNodeChild(node, pos);
      path_[++depth] = node;
    }
    last_depth_ = depth;
    return node;
  }

 private:
  const SemanticOcTree& tree_;
  const unsigned max_depth_;
  const SemanticOcTreeNode* path_[17];  ///< the nodes from the root to the last lookup
  unsigned last_depth_ = 0;             ///< deepest valid entry of path_
  octomap::OcTreeKey last_{0, 0, 0};  ///< any key: the first lookup starts at the root
};

/// The voxels a ray visits, in order, as octomap's computeRayKeys walks them (a 3-D
/// DDA, Amanatides & Woo), followed by the end voxel.
class ElementWalk {
 public:
  ElementWalk(const SemanticOcTree& tree, const octomap::point3d& origin, const octomap::point3d& end,
              const octomap::OcTreeKey& origin_key, const octomap::OcTreeKey& end_key)
      : current_(origin_key), end_(end_key), last_(origin_key == end_key) {
    octomap::point3d direction = end - origin;
    length_ = direction.norm();
    direction /= static_cast<float>(length_);
    for (int i = 0; i < 3; ++i) {
      step_[i] = direction(i) > 0.0f ? 1 : (direction(i) < 0.0f ? -1 : 0);
      if (step_[i] != 0) {
        const double border = tree.keyToCoord(current_[i]) + static_cast<float>(step_[i] * tree.getResolution() * 0.5);
        t_max_[i] = (border - origin(i)) / direction(i);
        t_delta_[i] = tree.getResolution() / std::fabs(direction(i));
      } else {
        t_max_[i] = t_delta_[i] = std::numeric_limits<double>::max();
      }
    }
    if (last_) current_ = end_;
  }
  const octomap::OcTreeKey& key() const { return current_; }
  /// Moves to the next element; false after the end voxel.
  bool next() {
    if (last_) return false;
    // Along the axis whose border comes first (ties as computeRayKeys breaks them),
    // selected without branches: which axis it is follows no pattern a branch
    // predictor could learn. Adding 0 leaves the others unchanged.
    const bool x_first = t_max_[0] < t_max_[1];
    const bool xy_first = (x_first ? t_max_[0] : t_max_[1]) < t_max_[2];
    const bool along[3] = {x_first && xy_first, !x_first && xy_first, !xy_first};
    for (int a = 0; a < 3; ++a) {
      current_.k[a] = static_cast<octomap::key_type>(current_.k[a] + (along[a] ? step_[a] : 0));
      t_max_[a] += along[a] ? t_delta_[a] : 0.0;
    }
    // As computeRayKeys: the walk ends on the end voxel, or, when discretisation
    // errors step past it, once the ray's length is exceeded; the end voxel closes it.
    if (current_ == end_ || std::min(std::min(t_max_[0], t_max_[1]), t_max_[2]) > length_) {
      current_ = end_;
      last_ = true;
    }
    return true;
  }

 private:
  octomap::OcTreeKey current_, end_;
  bool last_;
  int step_[3];
  double t_max_[3], t_delta_[3], length_;
};

/// The elements of a precomputed ray translated to a new origin voxel, with the
/// interface of ElementWalk.
class OffsetWalk {
 public:
  OffsetWalk(const octomap::OcTreeKey& origin, const RayKeyOffsets& ray) : origin_(origin), ray_(ray) { valid_ = set(); }
  bool valid() const { return valid_; }
  const octomap::OcTreeKey& key() const { return current_; }
  bool next() {
    ++index_;
    return valid_ = set();
  }

 private:
  bool set() {
    if (index_ >= ray_.offsets.size()) return false;
    for (int a = 0; a < 3; ++a) {
      const int32_t k = static_cast<int32_t>(origin_.k[a]) + ray_.offsets[index_][a];
      if (k < 0 || k > 0xFFFF) return false;
      current_.k[a] = static_cast<octomap::key_type>(k);
    }
    return true;
  }

  const octomap::OcTreeKey origin_;
  const RayKeyOffsets& ray_;
  size_t index_ = 0;
  bool valid_;
  octomap::OcTreeKey current_;
};

/// -log p(free) = log(1 + exp(l)) of an element with occupancy log-odds l, remembered
/// for the values met lately: a map holds few distinct ones. Direct-mapped.
class LogOccupiedRatio {
 public:
  double operator()(double occupancy) {
    uint64_t bits;
    std::memcpy(&bits, &occupancy, sizeof bits);
    Entry& e = entries_[(bits * 0x9E3779B97F4A7C15ull) >> (64 - kBits)];
    if (!(e.occupancy == occupancy)) {
      e.occupancy = occupancy;
      e.value = std::log1p(std::exp(occupancy));
    }
    return e.value;
  }

 private:
  static constexpr int kBits = 6;
  struct Entry {
    double occupancy = std::numeric_limits<double>::quiet_NaN();  ///< NaN: empty
    double value = 0.0;
  };
  std::array<Entry, 1u << kBits> entries_;
};

/// SRLE runs along the elements of `walk` (Def. 3): one lookup per leaf or unknown
/// cube, equal consecutive leaves merged, stopped once p(free) of the elements so far
/// falls below exp(log_free_limit).
template <class Walk>
SrleRay runsAlong(const SemanticOcTree& tree, double prior_occupancy, double log_free_limit, Walk& walk,
                  std::vector<octomap::OcTreeKey>* element_keys) {
  // Kept between rays. The ray is built here and copied once: its vector allocated at
  // the final size.
  struct Scratch {
    SrleRay ray;
    LogOccupiedRatio log_occupied_ratio;
  };
  thread_local const std::unique_ptr<Scratch> scratch = std::make_unique<Scratch>();
  SrleRay& ray = scratch->ray;
  LogOccupiedRatio& log_occupied_ratio = scratch->log_occupied_ratio;
  ray.runs.clear();
  ray.elements = 0;
  const unsigned max_depth = tree.getTreeDepth();
  LeafFinder leaves(tree);
  const bool stops = log_free_limit > -std::numeric_limits<double>::infinity();
  double log_free = 0.0;
  bool more = true;
  while (more && log_free >= log_free_limit) {
    // One lookup for the leaf (or unknown cube) of the current element, then along
    // the ray while the elements stay inside it.
    const octomap::OcTreeKey first = walk.key();
    unsigned depth;
    const SemanticOcTreeNode* node = leaves.find(first, depth);
    const unsigned shift = max_depth - depth;
    auto inCube = [&](const octomap::OcTreeKey& k) {
      for (int a = 0; a < 3; ++a)
        if ((k.k[a] >> shift) != (first.k[a] >> shift)) return false;
      return true;
    };
    int width = 0;
    do {
      if (element_keys) element_keys->push_back(walk.key());
      ++width;
      more = walk.next();
    } while (more && inCube(walk.key()));
    ray.append(width, node ? &node->semantics() : &tree.prior());
    // log p(free) = -log(1 + exp(occupancy log-odds)) per element; a leaf's value is
    // its occupancy log-odds.
    if (stops) log_free -= width * log_occupied_ratio(node ? node->getLogOdds() : prior_occupancy);
  }
  return ray;  // a copy
}

}  // namespace

SrleRay SrleRayCaster::cast(const octomap::point3d& origin, const octomap::point3d& direction, double max_range,
                            std::vector<octomap::OcTreeKey>* element_keys) const {
  if (element_keys) element_keys->clear();
  const double norm = direction.norm();
  octomap::OcTreeKey origin_key, end_key;
  if (!(norm > 0.0) || !std::isfinite(norm) || !(max_range > 0.0) || !std::isfinite(max_range) ||
      !tree_.coordToKeyChecked(origin, origin_key))
    return {};
  const octomap::point3d end = origin + direction * static_cast<float>(max_range / norm);
  if (!tree_.coordToKeyChecked(end, end_key)) return {};
  ElementWalk walk(tree_, origin, end, origin_key, end_key);
  return runsAlong(tree_, prior_occupancy_, log_free_limit_, walk, element_keys);
}

RayKeyOffsets SrleRayCaster::keyOffsets(const octomap::point3d& origin, const octomap::point3d& direction,
                                        double max_range) const {
  RayKeyOffsets ray;
  const double norm = direction.norm();
  octomap::OcTreeKey origin_key, end_key;
  if (!(norm > 0.0) || !std::isfinite(norm) || !(max_range > 0.0) || !std::isfinite(max_range) ||
      !tree_.coordToKeyChecked(origin, origin_key))
    return ray;
  const octomap::point3d end = origin + direction * static_cast<float>(max_range / norm);
  if (!tree_.coordToKeyChecked(end, end_key)) return ray;
  ElementWalk walk(tree_, origin, end, origin_key, end_key);
  do {
    std::array<int32_t, 3> offset;
    for (int a = 0; a < 3; ++a) offset[a] = static_cast<int32_t>(walk.key().k[a]) - origin_key.k[a];
    ray.offsets.push_back(offset);
  } while (walk.next());
  return ray;
}

SrleRay SrleRayCaster::cast(const octomap::OcTreeKey& origin_key, const RayKeyOffsets& offsets) const {
  OffsetWalk walk(origin_key, offsets);
  if (!walk.valid()) return {};
  return runsAlong(tree_, prior_occupancy_, log_free_limit_, walk, nullptr);
}

}  // namespace roam
