#ifndef SEMANTIC_OCTOMAP_TEST_HELPERS_H
#define SEMANTIC_OCTOMAP_TEST_HELPERS_H

#include <cstdlib>
#include <random>
#include <string>

#include "semantic_octomap/labelled_cloud_integrator.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {
namespace test {

/// Classes 1..n named "c<id>" with distinct colours.
inline ClassPalette makePalette(int n) {
  std::vector<SemanticClass> classes;
  for (int i = 1; i <= n; ++i)
    classes.push_back({static_cast<uint16_t>(i), "c" + std::to_string(i),
                       {static_cast<uint8_t>(40 * i), static_cast<uint8_t>(255 - 30 * i), static_cast<uint8_t>(7 * i)}});
  return ClassPalette(classes);
}

inline SemanticOcTreeOptions makeOptions(int num_classes, int num_stored, double resolution = 0.2) {
  SemanticOcTreeOptions o;
  o.resolution = resolution;
  o.num_stored_classes = num_stored;
  o.palette = makePalette(num_classes);
  return o;
}

/// A small random scene seen from a few origins: planes of labelled points with
/// colours, so trees get free space, several classes, colours and pruned leaves.
inline void fillRandomScene(SemanticOcTree& tree, unsigned seed, int clouds = 4) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  std::uniform_int_distribution<int> label(1, tree.palette().size());
  LabelledCloudIntegrator integrator;
  for (int c = 0; c < clouds; ++c) {
    LabelledCloud cloud;
    const octomap::point3d origin(u(rng) * 0.3f, u(rng) * 0.3f, 0.5f);
    for (int i = 0; i < 1500; ++i) {
      const float a = u(rng), b = u(rng);
      const int wall = i % 3;
      const octomap::point3d p = wall == 0 ? octomap::point3d(4.0f, a, b) : wall == 1 ? octomap::point3d(a, 4.0f, b)
                                                                                     : octomap::point3d(a, b, -1.0f);
      const uint16_t l = static_cast<uint16_t>(i % 5 == 0 ? label(rng) : wall + 1 > tree.palette().size() ? 1 : wall + 1);
      cloud.push_back(p, l, {static_cast<uint8_t>(i % 256), static_cast<uint8_t>(c * 40), 9});
    }
    integrator.integrate(tree, cloud, origin);
  }
}

/// ../shared beside the repository (compile-time default, ROAM_SHARED_DIR overrides).
inline std::string sharedDir() {
  const char* env = std::getenv("ROAM_SHARED_DIR");
  return env ? env : ROAM_SHARED_DIR;
}

}  // namespace test
}  // namespace roam

#endif
