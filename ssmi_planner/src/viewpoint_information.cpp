#include "ssmi_planner/viewpoint_information.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace roam {
namespace {

constexpr float kNotComputed = std::numeric_limits<float>::quiet_NaN();

uint64_t cellKey(int64_t wx, int64_t wy) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(wx)) << 32) | static_cast<uint32_t>(wy);
}
int64_t cellX(uint64_t key) { return static_cast<int32_t>(key >> 32); }
int64_t cellY(uint64_t key) { return static_cast<int32_t>(key & 0xFFFFFFFFu); }

double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("ViewpointInformation: " + what);
}

}  // namespace

ViewpointMode viewpointModeFromString(const std::string& name) {
  if (name == "exp2d") return ViewpointMode::kExp2d;
  if (name == "exp3d") return ViewpointMode::kExp3d;
  throw std::invalid_argument("viewpoint mode must be 'exp2d' or 'exp3d', got '" + name + "'");
}

ViewpointInformation::ViewpointInformation(const ViewpointInformationOptions& options)
    : options_(options), num_orientations_(options.num_orientations) {
  require(options.num_orientations >= 1, "num_orientations must be at least 1");
  require(options.planar_rays >= 1, "planar_rays must be at least 1");
  require(options.planar_fov > 0.0 && options.planar_fov <= 2.0 * M_PI, "planar_fov must lie in (0, 2 pi]");
  require(options.planar_range > 0.0 && std::isfinite(options.planar_range), "planar_range must be positive");
  require(!options.pattern.directions.empty() && options.pattern.max_range > 0.0 &&
              std::isfinite(options.pattern.max_range),
          "the sensor pattern needs rays and a positive max_range");
}

void ViewpointInformation::beginStep(const SemanticOcTree& tree, const OccupancyGrid2D& grid,
                                     const ViewpointGrid& viewpoints) {
  require(viewpoints.numOrientations() == num_orientations_, "the viewpoint grid has another number of orientations");
  require(viewpoints.width() == grid.width && viewpoints.height() == grid.height, "viewpoint grid and map differ");
  if (ray_resolution_ != tree.getResolution()) {
    cache_.clear();  // keyed by cells of the old resolution
    precomputeRays(tree);
  }
  tree_ = &tree;
  viewpoints_ = &viewpoints;
  if (options_.mode == ViewpointMode::kExp2d) {
    planar_map_ = std::make_unique<PlanarSemanticMap>(tree, grid, options_.band);
  } else {
    caster_ = std::make_unique<SrleRayCaster>(tree);
    caster_->setLogFreeLimit(TrajectoryInformation::kLogFreeLimit);
  }
  step_width_ = grid.width;
  step_.assign(static_cast<size_t>(grid.width) * grid.height * num_orientations_, kNotComputed);
}

void ViewpointInformation::precomputeRays(const SemanticOcTree& tree) {
  ray_resolution_ = tree.getResolution();
  planar_rays_.clear();
  planar_windows_.assign(num_orientations_, {});
  key_rays_.assign(num_orientations_, {});
  reference_keys_.clear();
  if (options_.mode == ViewpointMode::kExp2d) {
    for (int j = 0; j < options_.planar_rays; ++j)
      planar_rays_.push_back(
          PlanarRay::cast(2.0 * M_PI * j / options_.planar_rays, options_.planar_range / ray_resolution_));
    for (int r = 0; r < num_orientations_; ++r)
      for (int j = 0; j < options_.planar_rays; ++j)
        if (std::fabs(wrapAngle(2.0 * M_PI * j / options_.planar_rays - 2.0 * M_PI * r / num_orientations_)) <=
            options_.planar_fov / 2 + 1e-9)
          planar_windows_[r].push_back(j);
    return;
  }
  // Each orientation's rays from the sensor of a base on world cell (0, 0); a base on
  // cell (i, j) has its sensor exactly (i, j) voxels away, inside its voxel alike.
  const SrleRayCaster caster(tree);
  for (int r = 0; r < num_orientations_; ++r) {
    const Eigen::Matrix3d base_R = Eigen::AngleAxisd(2.0 * M_PI * r / num_orientations_, Eigen::Vector3d::UnitZ())
                                       .toRotationMatrix();
    const Eigen::Vector3d origin = Eigen::Vector3d(0.5 * ray_resolution_, 0.5 * ray_resolution_, 0.0) +
                                   base_R * options_.base_T_sensor.translation();
    const octomap::point3d o(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                             static_cast<float>(origin.z()));
    reference_keys_.push_back(tree.coordToKey(o));
    for (const Eigen::Vector3d& d : options_.pattern.directions) {
      const Eigen::Vector3d w = base_R * options_.base_T_sensor.linear() * d;
      key_rays_[r].push_back(caster.keyOffsets(
          o, octomap::point3d(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z())),
          options_.pattern.max_range));
    }
  }
}

double ViewpointInformation::rayValue(const SrleRay& ray) const {
  return options_.objective == RayObjective::kSsmi ? rayInformation(ray, tree_->model())
                                                   : binaryRayInformation(ray, tree_->options().sensor_model);
}

double ViewpointInformation::lookUp(int x, int y, int r) {
  std::vector<float>& entry = cache_[cellKey(viewpoints_->worldX(x), viewpoints_->worldY(y))];
  if (entry.empty()) entry.assign(num_orientations_, kNotComputed);
  if (std::isnan(entry[r])) {
    if (options_.mode == ViewpointMode::kExp2d)
      computePlanar(x, y, entry);
    else
      entry[r] = computeVolumetric(x, y, r);
  }
  return entry[r];
}

void ViewpointInformation::computePlanar(int x, int y, std::vector<float>& values) {
  // Every direction once; each orientation sums those in its field of view.
  thread_local std::vector<double> ray_values;
  thread_local SrleRay ray;  // its storage reused
  ray_values.resize(planar_rays_.size());
  for (size_t j = 0; j < planar_rays_.size(); ++j) {
    planar_map_->cast(x, y, planar_rays_[j], TrajectoryInformation::kLogFreeLimit, ray);
    ray_values[j] = rayValue(ray);
  }
  for (int r = 0; r < num_orientations_; ++r) {
    double sum = 0.0;
    for (int j : planar_windows_[r]) sum += ray_values[j];
    values[r] = static_cast<float>(sum);
  }
  computed_ += num_orientations_;
}

float ViewpointInformation::computeVolumetric(int x, int y, int r) {
  octomap::OcTreeKey origin = reference_keys_[r];
  origin.k[0] = static_cast<octomap::key_type>(origin.k[0] + viewpoints_->worldX(x));
  origin.k[1] = static_cast<octomap::key_type>(origin.k[1] + viewpoints_->worldY(y));
  double sum = 0.0;
  for (const RayKeyOffsets& ray : key_rays_[r]) sum += rayValue(caster_->cast(origin, ray));
  ++computed_;
  return static_cast<float>(sum);
}

double ViewpointInformation::reach() const {
  return options_.mode == ViewpointMode::kExp2d
             ? options_.planar_range
             : options_.pattern.max_range + options_.base_T_sensor.translation().head<2>().norm();
}

void ViewpointInformation::invalidate(const Eigen::AlignedBox3d& region) {
  // A cell's sensor sees at most reach() away from the cell centre (plus half a
  // cell's diagonal for the corners of the changed voxels).
  const double limit = reach() + ray_resolution_;
  for (auto it = cache_.begin(); it != cache_.end();) {
    const double cx = (cellX(it->first) + 0.5) * ray_resolution_, cy = (cellY(it->first) + 0.5) * ray_resolution_;
    const double dx = std::max({0.0, region.min().x() - cx, cx - region.max().x()});
    const double dy = std::max({0.0, region.min().y() - cy, cy - region.max().y()});
    if (dx * dx + dy * dy <= limit * limit)
      it = cache_.erase(it);
    else
      ++it;
  }
  viewpoints_ = nullptr;
  std::fill(step_.begin(), step_.end(), kNotComputed);
}

void ViewpointInformation::invalidateAll() {
  cache_.clear();
  viewpoints_ = nullptr;
  std::fill(step_.begin(), step_.end(), kNotComputed);
}

size_t ViewpointInformation::cachedViewpoints() const {
  size_t n = 0;
  for (const auto& [key, values] : cache_)
    for (float v : values) n += !std::isnan(v);
  return n;
}

}  // namespace roam
