#ifndef ROAM_SIM_RGBD_CAMERA_H
#define ROAM_SIM_RGBD_CAMERA_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

#include "roam_sim/april_tag.h"
#include "roam_sim/camera_model.h"
#include "roam_sim/world.h"

namespace roam {
namespace sim {

/// What separates the simulated sensor and segmentation from the ground truth.
struct RenderNoise {
  double range_sigma = 0.1;                     ///< [m], additive N(0, sigma) along each pixel ray
  double misclassification_probability = 0.05;  ///< a hit's label becomes another palette class

  /// Throws std::invalid_argument for a negative or non-finite sigma or a probability
  /// outside [0, 1].
  void validate() const;
};

using Rgb8 = std::array<uint8_t, 3>;

struct ClassColour {
  uint16_t id = 0;
  Rgb8 rgb{{0, 0, 0}};
};

/// How the world looks in the RGB image, and which classes the segmentation knows.
struct Appearance {
  /// The classes of the palette: their colours, and the classes a misclassified pixel
  /// is drawn from (uniformly, never its true class). Id 0 (free) does not belong here.
  std::vector<ClassColour> classes;
  /// World frame, pointing towards a distant light (a sun above and to one side), so
  /// faces of different orientation shade differently and consistently between views.
  Eigen::Vector3d light_direction = Eigen::Vector3d(0.4, 0.25, 1.0).normalized();
  double ambient = 0.35;            ///< brightness of a face turned away from the light, [0, 1]
  Rgb8 unknown_class_rgb{{128, 128, 128}};  ///< for a hit class missing from `classes`
  Rgb8 background_rgb{{170, 200, 230}};     ///< pixels with no return within max range

  /// Throws std::invalid_argument for class id 0, a repeated id, a zero light
  /// direction or an ambient term outside [0, 1].
  void validate() const;
};

/// One rendered frame: three row-major images of the camera's size, aligned pixel to
/// pixel (the depth, label and colour of the same surface point).
struct RgbdFrame {
  int width = 0, height = 0;
  std::vector<float> depth;     ///< 32FC1, metres of z-depth along the optical axis; 0: no return
  std::vector<uint16_t> label;  ///< mono16, segmented class; 0 where depth is 0
  std::vector<uint8_t> rgb;     ///< rgb8, 3 bytes per pixel

  float depthAt(int u, int v) const { return depth[v * width + u]; }
  uint16_t labelAt(int u, int v) const { return label[v * width + u]; }
  Rgb8 rgbAt(int u, int v) const {
    const uint8_t* p = &rgb[3 * (v * width + u)];
    return {{p[0], p[1], p[2]}};
  }
};

/// Renders what the RGB-D camera plus a semantic segmentation see from world_T_camera
/// (optical frame, see CameraModel): one ray per pixel centre, into the world and the
/// tags, the nearest surface within the camera's max range wins (a tag flush on a wall
/// wins, see kTagFlushTolerance).
///
/// Depth is the noisy range times the ray's z component; a noisy range <= 0 is no
/// return. A return may lie slightly beyond max range because the noise is added
/// after the cut, as a real sensor's noise is. Labels are misclassified per pixel; the
/// colour is the true class's, or on a tag its black and white averaged over the pixel's
/// area (so libapriltag finds its corners to sub-pixel accuracy), shaded by the
/// Lambertian term ambient + (1 - ambient) * max(0, n . light).
///
/// All randomness is a function of frame_seed and the pixel index, so the same
/// arguments give the same frame bit for bit; give every frame its own seed (e.g. a
/// hash of the robot's seed and the frame number). Thread-safe as World is.
/// Throws std::invalid_argument as RenderNoise and Appearance validate().
RgbdFrame render(const World& world, const CameraModel& camera, const Eigen::Isometry3d& world_T_camera,
                 const std::vector<AprilTagPlacement>& tags, const Appearance& appearance, const RenderNoise& noise,
                 uint64_t frame_seed);

}  // namespace sim
}  // namespace roam

#endif
