#include "roam_sim/rgbd_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "counter_rng.h"

namespace roam {
namespace sim {

void RenderNoise::validate() const {
  if (!std::isfinite(range_sigma) || range_sigma < 0)
    throw std::invalid_argument("RenderNoise: range sigma must be finite and >= 0");
  if (!(misclassification_probability >= 0 && misclassification_probability <= 1))
    throw std::invalid_argument("RenderNoise: misclassification probability must be in [0, 1]");
}

void Appearance::validate() const {
  for (size_t i = 0; i < classes.size(); ++i) {
    if (classes[i].id == 0) throw std::invalid_argument("Appearance: class id 0 is free space, not a class");
    for (size_t j = 0; j < i; ++j)
      if (classes[j].id == classes[i].id)
        throw std::invalid_argument("Appearance: class id " + std::to_string(classes[i].id) + " is repeated");
  }
  if (!light_direction.allFinite() || light_direction.norm() == 0)
    throw std::invalid_argument("Appearance: light direction must be a finite non-zero vector");
  if (!(ambient >= 0 && ambient <= 1)) throw std::invalid_argument("Appearance: ambient must be in [0, 1]");
}

namespace {

// Streams of CounterRng per pixel: range noise uses two (Box-Muller), the label two.
constexpr uint32_t kRangeStream = 0;
constexpr uint32_t kMisclassifyStream = 2;
constexpr uint32_t kWrongClassStream = 3;

// The per-frame lookups the pixel loop needs, built once instead of searched per pixel.
class Palette {
 public:
  explicit Palette(const Appearance& appearance) : appearance_(appearance) {
    uint16_t max_id = 0;
    for (const ClassColour& c : appearance.classes) max_id = std::max(max_id, c.id);
    index_.assign(max_id + 1, -1);
    for (size_t i = 0; i < appearance.classes.size(); ++i) index_[appearance.classes[i].id] = static_cast<int>(i);
  }

  Rgb8 colourOf(uint16_t id) const {
    const int i = id < index_.size() ? index_[id] : -1;
    return i >= 0 ? appearance_.classes[i].rgb : appearance_.unknown_class_rgb;
  }

  /// The segmentation's answer: with probability p a uniformly chosen palette class
  /// other than the true one (the true one may be absent from the palette, then all
  /// palette classes are candidates).
  uint16_t segment(uint16_t true_id, double p, const CounterRng& rng, uint64_t pixel) const {
    if (p <= 0 || rng.uniform(pixel, kMisclassifyStream) >= p) return true_id;
    const int n = static_cast<int>(appearance_.classes.size());
    const int true_index = true_id < index_.size() ? index_[true_id] : -1;
    const int candidates = true_index >= 0 ? n - 1 : n;
    if (candidates == 0) return true_id;
    int k = std::min(candidates - 1, static_cast<int>(rng.uniform(pixel, kWrongClassStream) * candidates));
    if (true_index >= 0 && k >= true_index) ++k;  // skip the true class
    return appearance_.classes[k].id;
  }

 private:
  const Appearance& appearance_;
  std::vector<int> index_;  // class id -> position in appearance.classes, -1 when absent
};

Rgb8 shade(const Rgb8& albedo, const Eigen::Vector3d& normal, const Eigen::Vector3d& light, double ambient) {
  const double lambert = std::max(0.0, normal.dot(light));
  const double brightness = ambient + (1.0 - ambient) * lambert;
  Rgb8 out;
  for (int c = 0; c < 3; ++c) out[c] = static_cast<uint8_t>(std::lround(std::min(255.0, albedo[c] * brightness)));
  return out;
}

// A pixel whose centre lands on a tag averages the pattern over this many x this many
// sub-pixel rays, as a real pixel integrates light over its area. With one sample per
// pixel the tag's edges jump by whole pixels: libapriltag's pose of a 0.4 m tag 1-2 m
// away is then off by up to 2.2 deg / 1.6 cm, with 4 x 4 samples by 1.3 deg / 0.6 cm
// (measured at 640 x 480). Only tag pixels pay for it: world classes are flat colours.
constexpr int kTagSamplesPerAxis = 4;

// Mean reflectance (0 black .. 1 white) of the tag over pixel (u, v). The centre ray
// decided that this pixel shows the tag (in range, unoccluded); the sub-rays only sample
// the pattern, so they have no range limit, and those that miss it (a pixel on its outer
// edge) do not count.
double tagReflectance(const AprilTagPlacement& tag, const CameraModel& camera, int u, int v,
                      const Eigen::Matrix3d& world_R_camera, const Eigen::Vector3d& origin) {
  int hits = 0, white = 0;
  for (int i = 0; i < kTagSamplesPerAxis; ++i) {
    for (int j = 0; j < kTagSamplesPerAxis; ++j) {
      const double du = (i + 0.5) / kTagSamplesPerAxis - 0.5, dv = (j + 0.5) / kTagSamplesPerAxis - 0.5;
      const std::optional<TagHit> hit =
          tag.intersect(origin, world_R_camera * camera.ray(u + du, v + dv), std::numeric_limits<double>::infinity());
      if (!hit) continue;
      ++hits;
      white += hit->white ? 1 : 0;
    }
  }
  return hits > 0 ? static_cast<double>(white) / hits : 0.0;
}

}  // namespace

RgbdFrame render(const World& world, const CameraModel& camera, const Eigen::Isometry3d& world_T_camera,
                 const std::vector<AprilTagPlacement>& tags, const Appearance& appearance, const RenderNoise& noise,
                 uint64_t frame_seed) {
  noise.validate();
  appearance.validate();
  const Palette palette(appearance);
  const CounterRng rng(frame_seed);
  const Eigen::Vector3d light = appearance.light_direction.normalized();
  const Eigen::Matrix3d world_R_camera = world_T_camera.linear();
  const Eigen::Vector3d origin = world_T_camera.translation();
  const double max_range = camera.maxRange();

  RgbdFrame frame;
  frame.width = camera.width();
  frame.height = camera.height();
  const size_t pixels = static_cast<size_t>(frame.width) * frame.height;
  frame.depth.assign(pixels, 0.0f);
  frame.label.assign(pixels, 0);
  frame.rgb.resize(3 * pixels);

  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const size_t pixel = static_cast<size_t>(v) * frame.width + u;
      const Eigen::Vector3d ray = camera.ray(u, v);
      const Eigen::Vector3d direction = world_R_camera * ray;

      const RayHit world_hit = world.castRay(origin, direction, max_range);
      double range = world_hit.hit() ? world_hit.range : std::numeric_limits<double>::infinity();
      uint16_t class_id = world_hit.class_id;
      Eigen::Vector3d normal = world_hit.normal;
      const AprilTagPlacement* visible_tag = nullptr;
      for (const AprilTagPlacement& tag : tags) {
        const std::optional<TagHit> tag_hit = tag.intersect(origin, direction, max_range);
        if (tag_hit && tag_hit->range <= range + kTagFlushTolerance) {
          range = tag_hit->range;
          class_id = tag.classId();
          normal = tag_hit->normal;
          visible_tag = &tag;
        }
      }
      Rgb8 albedo = palette.colourOf(class_id);
      if (visible_tag) {
        const auto grey = static_cast<uint8_t>(
            std::lround(255.0 * tagReflectance(*visible_tag, camera, u, v, world_R_camera, origin)));
        albedo = {{grey, grey, grey}};
      }

      uint8_t* rgb = &frame.rgb[3 * pixel];
      if (class_id == 0) {
        std::copy(appearance.background_rgb.begin(), appearance.background_rgb.end(), rgb);
        continue;
      }
      const Rgb8 colour = shade(albedo, normal, light, appearance.ambient);
      std::copy(colour.begin(), colour.end(), rgb);
      const double noisy_range = range + noise.range_sigma * rng.gaussian(pixel, kRangeStream);
      if (noisy_range <= 0) continue;  // noise cannot put a surface behind the camera
      frame.depth[pixel] = static_cast<float>(noisy_range * ray.z());
      frame.label[pixel] = palette.segment(class_id, noise.misclassification_probability, rng, pixel);
    }
  }
  return frame;
}

}  // namespace sim
}  // namespace roam
