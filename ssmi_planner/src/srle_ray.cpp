#include "ssmi_planner/srle_ray.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace roam {
namespace {

/// The deepest node covering `key` and its depth; nullptr with the depth of the
/// unknown cube when the key lies in unknown space.
const SemanticOcTreeNode* leafAt(const SemanticOcTree& tree, const octomap::OcTreeKey& key, unsigned& depth) {
  const SemanticOcTreeNode* node = tree.getRoot();
  depth = 0;
  if (node == nullptr) return nullptr;
  const unsigned max_depth = tree.getTreeDepth();
  while (depth < max_depth && tree.nodeHasChildren(node)) {
    const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(max_depth - 1 - depth));
    ++depth;
    if (!tree.nodeChildExists(node, pos)) return nullptr;  // the unknown child cube at `depth`
    node = tree.getNodeChild(node, pos);
  }
  return node;
}

}  // namespace

SrleRay castSrleRay(const SemanticOcTree& tree, const octomap::point3d& origin, const octomap::point3d& direction,
                    double max_range, std::vector<octomap::OcTreeKey>* element_keys) {
  SrleRay ray;
  if (element_keys) element_keys->clear();
  const double norm = direction.norm();
  octomap::OcTreeKey key;
  if (!(norm > 0.0) || !std::isfinite(norm) || !(max_range > 0.0) || !tree.coordToKeyChecked(origin, key)) return ray;
  const octomap::point3d dir = direction * static_cast<float>(1.0 / norm);
  const octomap::point3d end = origin + dir * static_cast<float>(max_range);
  octomap::KeyRay keys;
  if (!tree.computeRayKeys(origin, end, keys)) return ray;
  octomap::OcTreeKey end_key;
  tree.coordToKeyChecked(end, end_key);

  // Walk the element keys (octomap's own DDA, so N matches its ray casting) and jump
  // over every element that stays inside the leaf or unknown cube of the last lookup.
  std::vector<octomap::OcTreeKey> elements(keys.begin(), keys.end());
  elements.push_back(end_key);
  const unsigned max_depth = tree.getTreeDepth();
  size_t i = 0;
  while (i < elements.size()) {
    unsigned depth;
    const SemanticOcTreeNode* node = leafAt(tree, elements[i], depth);
    const unsigned shift = max_depth - depth;  // the cube holds keys equal above `shift` bits
    auto inCube = [&](const octomap::OcTreeKey& k) {
      for (int a = 0; a < 3; ++a)
        if ((k.k[a] >> shift) != (elements[i].k[a] >> shift)) return false;
      return true;
    };
    size_t j = i + 1;
    while (j < elements.size() && inCube(elements[j])) ++j;
    const SemanticLogOdds& h = node ? node->semantics() : tree.prior();
    const int width = static_cast<int>(j - i);
    if (!ray.runs.empty() && ray.runs.back().log_odds == h)
      ray.runs.back().width += width;
    else
      ray.runs.push_back({width, h});
    ray.elements += width;
    i = j;
  }
  if (element_keys) element_keys->swap(elements);
  return ray;
}

}  // namespace roam
