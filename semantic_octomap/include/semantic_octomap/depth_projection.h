#ifndef SEMANTIC_OCTOMAP_DEPTH_PROJECTION_H
#define SEMANTIC_OCTOMAP_DEPTH_PROJECTION_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "semantic_octomap/labelled_cloud.h"

namespace roam {

/// Pinhole model of a rectified camera (no distortion, no skew).
struct PinholeCamera {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;

  /// From CameraInfo fields: width, height and the row-major 3x3 K. K describes the
  /// raw image; it equals the rectified image's intrinsics only when D is all zero.
  /// Throws std::invalid_argument when K has skew or its last row is not (0, 0, 1),
  /// and as validate() does.
  static PinholeCamera fromK(int width, int height, const std::array<double, 9>& K);
  /// From CameraInfo fields: width, height and the row-major 3x4 P, which holds the
  /// intrinsics of the rectified image (what image_proc's image_rect is). The stereo
  /// baseline terms P[3], P[7] are ignored: points stay in this camera's own frame.
  /// Throws std::invalid_argument as fromK() does.
  static PinholeCamera fromP(int width, int height, const std::array<double, 12>& P);
  /// Throws std::invalid_argument (non-positive size or focal length, non-finite values).
  void validate() const;
};

/// What a pixel without a usable depth (or beyond max_range) contributes.
enum class MissingDepth {
  kSkip,     ///< nothing
  kFreeRay,  ///< a label-0 point at max_range along the pixel ray: space seen free up to there
};

/// Parses "skip" / "free_ray"; throws std::invalid_argument otherwise.
MissingDepth missingDepthFromString(const std::string& name);

struct DepthProjectionOptions {
  int decimation = 1;       ///< use every n-th pixel in u and v (u = 0, n, 2n, ...), >= 1
  double max_range = 10.0;  ///< [m], Euclidean along the pixel ray, finite and > 0
  MissingDepth missing_depth = MissingDepth::kSkip;

  /// Throws std::invalid_argument naming the bad option.
  void validate() const;
};

/// A view of image memory as sensor_msgs/Image holds it. Not owning: the memory must
/// outlive the projectDepthLabels() call.
struct ImageView {
  const uint8_t* data = nullptr;
  int width = 0, height = 0;
  size_t step = 0;          ///< bytes per row, >= width * bytes per pixel
  bool big_endian = false;  ///< byte order of 16- and 32-bit pixels (Image::is_bigendian)
  size_t size = 0;          ///< bytes readable at data (Image::data.size()), >= step * height
};

enum class DepthEncoding { kMillimetres16, kMetres32 };  ///< "16UC1" (mm) / "32FC1" (m)
enum class LabelEncoding { kMono8, kMono16 };            ///< "mono8" or "8UC1" / "mono16" or "16UC1"
enum class ColourEncoding { kRgb8, kBgr8 };              ///< "rgb8" / "bgr8"

/// Map a sensor_msgs/Image encoding string to the enum; throw std::invalid_argument
/// listing the accepted ones.
DepthEncoding depthEncodingFromString(const std::string& encoding);
LabelEncoding labelEncodingFromString(const std::string& encoding);
ColourEncoding colourEncodingFromString(const std::string& encoding);

/// What happened to the pixels of one image pair. Every used pixel lands in exactly
/// one of points, free_labels, missing_depth and beyond_max_range.
struct ProjectionReport {
  size_t pixels_used = 0;       ///< pixels visited after decimation
  size_t points = 0;            ///< labelled end points emitted (hits: non-zero class)
  size_t free_labels = 0;       ///< valid depth but class 0: emitted at the depth, label 0 (free ray to there)
  size_t free_rays = 0;         ///< label-0 points emitted at max_range (kFreeRay only)
  size_t missing_depth = 0;     ///< depth 0 / NaN / inf / negative
  size_t beyond_max_range = 0;  ///< valid depth farther than max_range
};

/// Back-projects every used pixel (u, v) with z-depth d (REP 118: along the optical
/// axis; optical frame x right, y down, z forward) to p = ((u - cx) d / fx, (v - cy) d / fy, d)
/// with the pixel's class id (and colour when rgb != nullptr), in the camera's
/// optical frame; points are ordered row by row.
/// A missing depth is skipped, or with kFreeRay becomes a point at max_range along the
/// pixel ray with label 0. A depth whose Euclidean range exceeds max_range likewise is
/// dropped (kSkip) or becomes a label-0 point at max_range (kFreeRay) — never a hit.
/// The colour of a label-0 point is still its pixel's, so colours stay parallel to points.
/// Throws std::invalid_argument when the camera or options are invalid, an image's size
/// differs from the camera's, a step is too small for the width, size is too small for
/// step * height, or data is null.
LabelledCloud projectDepthLabels(const PinholeCamera& camera, const ImageView& depth, DepthEncoding depth_encoding,
                                 const ImageView& labels, LabelEncoding label_encoding, const ImageView* rgb,
                                 ColourEncoding colour_encoding, const DepthProjectionOptions& options,
                                 ProjectionReport* report = nullptr);

}  // namespace roam

#endif
