#ifndef ROAM_ALIGNMENT_GREY_IMAGE_H
#define ROAM_ALIGNMENT_GREY_IMAGE_H

// The 8-bit grey image libapriltag detects on, made from a camera's colour or mono
// image. Kept free of ROS types: the encodings are the plain strings of
// sensor_msgs/image_encodings so that the adapter passes them through unchanged.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace roam {
namespace alignment {

/// Row-major, one byte per pixel, rows packed (stride = width).
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;
};

/// The 8-bit layouts an RGB camera driver publishes.
enum class PixelFormat { kMono8, kRgb8, kBgr8, kRgba8, kBgra8 };

/// "mono8", "rgb8", "bgr8", "rgba8", "bgra8"; nullopt for any other encoding.
std::optional<PixelFormat> pixelFormatFromEncoding(const std::string& encoding);

/// Luma Y' = 0.299 R + 0.587 G + 0.114 B (ITU-R BT.601, the weights OpenCV's
/// cvtColor uses) of `height` rows of `step` bytes each. Throws std::invalid_argument
/// for a non-positive size, a step shorter than a row, or data shorter than the image.
GreyImage toGrey(const uint8_t* data, size_t size, int width, int height, size_t step, PixelFormat format);

}  // namespace alignment
}  // namespace roam

#endif
