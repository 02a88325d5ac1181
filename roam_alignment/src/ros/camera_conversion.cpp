#include "roam_alignment/ros/camera_conversion.h"

#include <stdexcept>
#include <string>

namespace roam {

alignment::GreyImage greyFromImage(const sensor_msgs::Image& image) {
  const std::optional<alignment::PixelFormat> format = alignment::pixelFormatFromEncoding(image.encoding);
  if (!format)
    throw std::invalid_argument("encoding '" + image.encoding + "' is not one of mono8, rgb8, bgr8, rgba8, bgra8");
  return alignment::toGrey(image.data.data(), image.data.size(), static_cast<int>(image.width),
                           static_cast<int>(image.height), image.step, *format);
}

alignment::PinholeIntrinsics intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info) {
  const alignment::PinholeIntrinsics k{info.K[0], info.K[4], info.K[2], info.K[5]};
  if (!k.valid())
    throw std::invalid_argument("camera_info K has fx = " + std::to_string(k.fx) + ", fy = " + std::to_string(k.fy) +
                                ": an uncalibrated camera");
  return k;
}

bool hasDistortion(const sensor_msgs::CameraInfo& info) {
  for (const double d : info.D)
    if (d != 0.0) return true;
  return false;
}

}  // namespace roam
