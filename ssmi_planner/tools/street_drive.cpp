#include "street_drive.h"

#include <cmath>

namespace roam {
namespace synthetic {

StreetDrive::StreetDrive(double resolution) : scene_(street::makeScene()), camera_(street::camera()) {
  SemanticOcTreeOptions options;
  options.resolution = resolution;
  options.palette = street::palette();
  tree_ = std::make_unique<SemanticOcTree>(options);
  render_.max_range = kMaxRange;
  render_.noise.range_sigma = 0.1;
  render_.noise.mislabel_rate = 0.05;
  render_.noise.classes = street::classIds();
}

CameraPose StreetDrive::pose(int i) {
  return CameraPose::fromYawPitch(point3d(0.5f * i, 0.0f, 1.5f), 0.4 * std::sin(0.7 * i));
}

Eigen::AlignedBox3d StreetDrive::next() {
  const CameraPose camera_pose = pose(frame_++);
  const Rendering image = render(scene_, camera_, camera_pose, render_, rng_);
  LabelledCloud cloud;
  Eigen::AlignedBox3d changed;
  auto extend = [&](const point3d& p) { changed.extend(Eigen::Vector3d(p.x(), p.y(), p.z())); };
  extend(camera_pose.position);
  for (int v = 0; v < camera_.height; ++v)
    for (int u = 0; u < camera_.width; ++u) {
      const size_t k = image.index(u, v);
      // No return within range: a free ray to the max range (class 0).
      const bool returned = image.range[k] > 0.0f;
      const point3d p =
          camera_pose.position + camera_pose.pixelRay(camera_, u, v) * (returned ? image.range[k] : kMaxRange);
      cloud.push_back(p, returned ? image.labels[k] : kFreeClassId);
      extend(p);
    }
  integrator_.integrate(*tree_, cloud, camera_pose.position);
  // Fast mode casts to voxel centres: half a voxel more on every side.
  const double half = tree_->getResolution() / 2;
  changed.min().array() -= half;
  changed.max().array() += half;
  return changed;
}

}  // namespace synthetic
}  // namespace roam
