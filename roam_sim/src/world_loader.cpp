#include "roam_sim/world_loader.h"

#include <cstdio>
#include <stdexcept>

#include "roam_sim/height_class_rules.h"
#include "roam_sim/octomap_world.h"
#include "roam_sim/office_world.h"
#include "roam_sim/village_world.h"

namespace roam {
namespace sim {

namespace {

constexpr double kProceduralResolution = 0.05;  // [m] issue 5: ground truth at a fine resolution
constexpr double kOfficeSize = 30.0;            // [m]
constexpr double kVillageSize = 100.0;          // [m]

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// ": 0.050 m voxels, 123456 solid"
std::string voxelsText(const VoxelWorld& world) {
  char text[64];
  std::snprintf(text, sizeof(text), ": %.3f m voxels, %zu solid", world.resolution(), world.solidVoxelCount());
  return text;
}

}  // namespace

LoadedWorld loadWorld(const WorldSpec& spec) {
  if (!(spec.resolution >= 0.0)) throw std::invalid_argument("world resolution must be positive (0: the default)");
  if (!(spec.size >= 0.0)) throw std::invalid_argument("world size must be positive (0: the default)");
  const bool office = spec.world == "office", village = spec.world == "village";
  if (office || village) {
    const double size = spec.size > 0.0 ? spec.size : office ? kOfficeSize : kVillageSize;
    const double resolution = spec.resolution > 0.0 ? spec.resolution : kProceduralResolution;
    VoxelWorld world = [&] {
      if (office) {
        OfficeOptions options;
        options.resolution = resolution;
        options.door_width = spec.door_width;
        return makeOffice(spec.seed, size, options);
      }
      VillageOptions options;
      options.resolution = resolution;
      return makeVillage(spec.seed, size, options);
    }();
    char what[96];
    std::snprintf(what, sizeof(what), "%s (seed %u, %g m)", spec.world.c_str(), spec.seed, size);
    const std::string description = what + voxelsText(world);
    return {std::move(world), description};
  }
  if (endsWith(spec.world, ".bt") || endsWith(spec.world, ".ot")) {
    const HeightClassRules rules =
        spec.class_rules.empty() ? HeightClassRules::defaults() : HeightClassRules::fromFile(spec.class_rules);
    VoxelWorld world = loadOctomapWorld(spec.world, rules, spec.resolution);
    const std::string description =
        spec.world + (spec.class_rules.empty() ? "" : " labelled by " + spec.class_rules) + voxelsText(world);
    return {std::move(world), description};
  }
  throw std::invalid_argument("world: 'office', 'village' or a path to a .bt / .ot file, got '" + spec.world + "'");
}

}  // namespace sim
}  // namespace roam
