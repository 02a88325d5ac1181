#ifndef SEMANTIC_OCTOMAP_TOOLS_SYNTHETIC_SCENE_H
#define SEMANTIC_OCTOMAP_TOOLS_SYNTHETIC_SCENE_H

// An analytic synthetic scene for benchmarks, bag generators and tests (ROS-free):
// axis-aligned labelled boxes, seen by a pinhole camera that renders a z-depth image,
// a label image and an RGB image, with seeded range and label noise.
//
// Frames: the scene is in a world frame with z up (REP 103). A camera pose gives the
// world-frame axes of the camera's optical frame (REP 103/118: x right, y down,
// z forward) and its centre.

#include <octomap/octomap_types.h>

#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "semantic_octomap/class_palette.h"

namespace roam {
namespace synthetic {

using octomap::point3d;

/// A solid axis-aligned box [lo, hi] of one class.
struct Box {
  point3d lo, hi;
  uint16_t class_id = 0;

  bool contains(const point3d& p) const {
    return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y() && p.z() >= lo.z() &&
           p.z() <= hi.z();
  }
};

/// The nearest box a ray enters.
struct Hit {
  double range = std::numeric_limits<double>::infinity();  ///< along the (unit) ray; inf: no box
  uint16_t class_id = 0;                                    ///< 0: no box
  int axis = -1;  ///< axis of the face the ray enters through (0 x, 1 y, 2 z); -1 if none or inside

  bool hit() const { return class_id != 0; }
};

/// Labelled boxes in the world frame. A point inside several boxes belongs to the
/// first of them in `boxes`.
struct Scene {
  std::vector<Box> boxes;

  /// Slab test against every box; the nearest entry wins. A ray starting inside a
  /// box hits it at range 0.
  Hit castRay(const point3d& origin, const point3d& direction) const;
  /// Class of the first box containing p, 0 (free) when none does.
  uint16_t classAt(const point3d& p) const;
};

/// Pinhole intrinsics (no distortion): pixel (u, v) at integer coordinates sees
/// the optical-frame direction ((u - cx) / fx, (v - cy) / fy, 1).
struct Intrinsics {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

/// Where a camera is: its optical centre and the world-frame axes of its optical frame.
struct CameraPose {
  point3d position;
  point3d right{1, 0, 0};    ///< optical x
  point3d down{0, 1, 0};     ///< optical y
  point3d forward{0, 0, 1};  ///< optical z, the viewing direction

  /// A camera at `position` looking horizontally along heading `yaw` (about world z),
  /// tilted down by `pitch` [rad] (positive looks down).
  static CameraPose fromYawPitch(const point3d& position, double yaw, double pitch = 0.0);
  /// From the rotation world_R_optical (row-major 3x3: its columns are right, down, forward).
  static CameraPose fromRotation(const point3d& position, const std::array<double, 9>& world_R_optical);

  /// Unit world-frame direction of the ray through pixel (u, v).
  point3d pixelRay(const Intrinsics& camera, int u, int v) const;
};

/// Seeded sensor imperfections; the defaults are a perfect sensor.
struct NoiseOptions {
  double range_sigma = 0.0;    ///< [m] Gaussian noise along the ray, on every return
  double mislabel_rate = 0.0;  ///< probability that a return's label is replaced...
  std::vector<uint16_t> classes;  ///< ...by another of these, uniformly (its own class excluded)
};

struct RenderOptions {
  double max_range = 10.0;  ///< [m] along the ray; nothing farther is returned
  NoiseOptions noise;
  /// Colours for the RGB image by (true) class id; empty: no RGB image is rendered.
  std::vector<SemanticClass> colours;
};

/// One rendered frame, images row-major (index v * width + u).
struct Rendering {
  int width = 0, height = 0;
  /// Range along the pixel ray with noise [m]; 0: no return within max_range.
  std::vector<float> range;
  /// z-depth (REP 118, along the optical axis) with noise [m]; 0: no return.
  std::vector<float> depth;
  /// Class id seen (after label noise); 0: no return.
  std::vector<uint16_t> labels;
  /// Noise-free class id of the surface hit; 0: no return.
  std::vector<uint16_t> true_labels;
  /// 3 bytes (r, g, b) per pixel, shaded class colours; empty when no colours were given.
  std::vector<uint8_t> rgb;

  size_t index(int u, int v) const { return static_cast<size_t>(v) * width + u; }
};

/// Renders `scene` from `pose`. Random numbers come from `rng` in a fixed order
/// (per pixel row by row: range noise, then label noise, only for returns), so a
/// seeded generator reproduces a stream frame by frame.
Rendering render(const Scene& scene, const Intrinsics& camera, const CameraPose& pose, const RenderOptions& options,
                 std::mt19937& rng);

/// Draws uniformly one of `classes` other than `class_id` (any of them when class_id
/// is not listed). `classes` must hold at least two ids.
uint16_t otherClass(uint16_t class_id, const std::vector<uint16_t>& classes, std::mt19937& rng);

// --- The street of bench_mapping ------------------------------------------------------

namespace street {
enum Class : uint16_t { kRoad = 1, kSidewalk, kBuilding, kCar, kVegetation, kPole };
/// Cityscapes colours, for display only.
ClassPalette palette();
/// The ids 1..6.
std::vector<uint16_t> classIds();
/// A street along +x (z up): road, raised sidewalks, buildings with alleys, one
/// closing the street ahead, parked cars, trees and poles.
Scene makeScene();
/// The benchmark's 640x480 camera (fx = fy = 525).
Intrinsics camera();
}  // namespace street

// --- An office room ------------------------------------------------------------------

namespace office {
/// The ids of config/classes_office.yaml.
enum Class : uint16_t { kFloor = 1, kWall, kCeiling, kDoor, kTable, kChair, kCabinet };
/// The colours of config/classes_office.yaml.
ClassPalette palette();
std::vector<uint16_t> classIds();

/// Room interior [-kHalfX, kHalfX] x [-kHalfY, kHalfY] x [0, kHeight]; walls, floor and
/// ceiling are kWallThickness thick outside it. Faces lie on multiples of 0.2 m, so
/// at 0.2 m (or 0.1 m) resolution every voxel is either inside a box or outside it.
constexpr float kHalfX = 3.0f, kHalfY = 2.4f, kHeight = 2.6f, kWallThickness = 0.2f;
/// The table: top [kTableLo, kTableHi], on four legs.
const point3d kTableLo(-2.2f, 0.8f, 0.72f), kTableHi(-1.0f, 1.6f, 0.8f);
/// A tall free-standing cabinet in front of the +x wall; the strip between it and
/// the wall is hidden from a camera near the room centre.
const point3d kCabinetLo(2.2f, -1.2f, 0.0f), kCabinetHi(2.6f, 0.4f, 1.8f);

/// Floor, four walls, ceiling, a door in the +y wall, a table with two chairs, the cabinet.
Scene makeScene();
}  // namespace office

}  // namespace synthetic
}  // namespace roam

#endif
