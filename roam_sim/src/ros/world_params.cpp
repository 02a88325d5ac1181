#include "roam_sim/ros/world_params.h"
#include "semantic_octomap/ros/param_checks.h"

#include <stdexcept>
#include <string>

namespace roam {
namespace sim {

WorldSpec worldSpecFromParams(const ros::NodeHandle& pnh) {
  WorldSpec spec;
  pnh.param("world", spec.world, spec.world);
  int seed = 0;
  pnh.param("world_seed", seed, seed);
  if (seed < 0) badParam("world_seed", "must not be negative");
  spec.seed = static_cast<uint32_t>(seed);
  pnh.param("world_size", spec.size, spec.size);
  if (!(spec.size >= 0.0)) badParam("world_size", "must not be negative (0: the world's default)");
  // Unset means the world's own default (0.05 m, or the OctoMap file's resolution).
  if (pnh.getParam("world_resolution", spec.resolution) && !(spec.resolution > 0.0))
    badParam("world_resolution", "must be positive");
  pnh.param("world_door_width", spec.door_width, spec.door_width);
  pnh.param("class_rules", spec.class_rules, spec.class_rules);
  return spec;
}

LoadedWorld loadWorldFromParams(const ros::NodeHandle& pnh) {
  const WorldSpec spec = worldSpecFromParams(pnh);
  try {
    return loadWorld(spec);
  } catch (const std::exception& e) {
    badParam("world", "cannot build '" + spec.world + "': " + e.what());
  }
}

}  // namespace sim
}  // namespace roam
