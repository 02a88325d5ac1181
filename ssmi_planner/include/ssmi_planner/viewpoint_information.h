#ifndef SSMI_PLANNER_VIEWPOINT_INFORMATION_H
#define SSMI_PLANNER_VIEWPOINT_INFORMATION_H

#include <Eigen/Geometry>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "ssmi_planner/planar_semantic_map.h"
#include "ssmi_planner/sensor_pattern.h"
#include "ssmi_planner/trajectory_information.h"
#include "ssmi_planner/viewpoint_grid.h"

namespace roam {

/// How a viewpoint's rays meet the map (Sec. 5.5.2): Exp-2D casts a planar fan
/// through the projected map, Exp-3D the 3-D sensor pattern through the octree.
enum class ViewpointMode { kExp2d, kExp3d };
/// "exp2d" | "exp3d"; throws std::invalid_argument.
ViewpointMode viewpointModeFromString(const std::string& name);

struct ViewpointInformationOptions {
  ViewpointMode mode = ViewpointMode::kExp2d;
  RayObjective objective = RayObjective::kSsmi;
  /// |R| of Def. 4: headings every 2 pi / num_orientations (45 degrees).
  int num_orientations = 8;
  /// z band and ground classes of the projected map (the planar map of Exp-2D, the
  /// voxels of Exp-3D's free distance).
  GridProjectionOptions band;

  // Exp-2D: a planar fan from the viewpoint's cell, as the 90-degree 10 m LiDAR of
  // Sec. 5.5.1. `planar_rays` directions over the full circle are cast once per cell
  // and shared by the orientations whose field of view holds them. The sensor's
  // offset on the base is neglected in the plane (below the planar model's accuracy).
  int planar_rays = 32;
  double planar_fov = M_PI / 2;  ///< [rad]
  double planar_range = 10.0;    ///< [m]

  // Exp-3D: the rays of `pattern` (sensor frame) from the sensor at
  // V * base_T_sensor, up to pattern.max_range.
  SensorPattern pattern = SensorPattern::lidar(16, M_PI / 2, 4, -0.3, 0.3, 10.0);
  Eigen::Isometry3d base_T_sensor = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.5));
};

/// I(m; z | V) for the viewpoints V of a ViewpointGrid (Sec. 5.4): the rays of each
/// orientation are cast once at the origin (Alg. 4 line 1) and translated to every
/// viewpoint; a viewpoint's information, SSMI (or FSMI) summed over its rays by SRLE
/// runs (Prop. 3), is computed the first time it is asked for and cached ACROSS
/// planning steps until the map changes within that viewpoint's field of view.
///
/// The map owner reports changes: invalidate(region) after integrating observations
/// (a cloud changes at most the box spanned by its sensor origin and end points),
/// invalidateAll() when the map is replaced. A cached viewpoint is dropped when the
/// changed box comes within its sensor's reach (max range plus the sensor's offset on
/// the base) of its position.
class ViewpointInformation {
 public:
  /// Throws std::invalid_argument for bad options.
  explicit ViewpointInformation(const ViewpointInformationOptions& options);

  const ViewpointInformationOptions& options() const { return options_; }

  /// Starts a planning step on `tree`, its projected `grid` and the viewpoint grid on
  /// it (of options().num_orientations orientations). All three must stay unchanged
  /// while the step's information() is asked for. Throws std::invalid_argument when
  /// the orientation count differs.
  void beginStep(const SemanticOcTree& tree, const OccupancyGrid2D& grid, const ViewpointGrid& viewpoints);

  /// [nats] of viewpoint (x, y, r) of the current step's grid (x, y inside it).
  /// Throws std::logic_error outside a planning step.
  double information(int x, int y, int r) {
    if (!viewpoints_) throw std::logic_error("ViewpointInformation: information() outside a planning step");
    float& value = step_[(static_cast<size_t>(y) * step_width_ + x) * num_orientations_ + r];
    if (std::isnan(value)) value = lookUp(x, y, r);
    return value;
  }

  /// Both end the current step: information() throws std::logic_error until the
  /// next beginStep().
  void invalidate(const Eigen::AlignedBox3d& region);
  void invalidateAll();

  /// Viewpoints held in the cache, and those computed (ray cast) since construction.
  size_t cachedViewpoints() const;
  size_t computedViewpoints() const { return computed_; }

 private:
  double lookUp(int x, int y, int r);
  void precomputeRays(const SemanticOcTree& tree);
  void computePlanar(int x, int y, std::vector<float>& values);
  float computeVolumetric(int x, int y, int r);
  double rayValue(const SrleRay& ray) const;
  /// How far from its position a viewpoint's rays reach in the plane [m].
  double reach() const;

  ViewpointInformationOptions options_;
  int num_orientations_;
  const SemanticOcTree* tree_ = nullptr;
  const ViewpointGrid* viewpoints_ = nullptr;
  std::unique_ptr<PlanarSemanticMap> planar_map_;
  std::unique_ptr<SrleRayCaster> caster_;

  // Precomputed rays (Alg. 4 line 1), for the resolution they were cast at.
  double ray_resolution_ = 0.0;
  std::vector<PlanarRay> planar_rays_;                 ///< Exp-2D, per direction
  std::vector<std::vector<int>> planar_windows_;       ///< Exp-2D, the directions of each orientation
  std::vector<std::vector<RayKeyOffsets>> key_rays_;   ///< Exp-3D, per orientation, per pattern ray
  std::vector<octomap::OcTreeKey> reference_keys_;     ///< Exp-3D, origin voxel of each orientation's rays

  /// Per world cell (ViewpointGrid::worldX/Y), the information of its orientations
  /// (NaN: not computed).
  std::unordered_map<uint64_t, std::vector<float>> cache_;
  /// The current step's values per (cell, orientation), NaN until first asked.
  std::vector<float> step_;
  int step_width_ = 0;
  size_t computed_ = 0;
};

}  // namespace roam

#endif
