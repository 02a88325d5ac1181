#ifndef ROAM_ALIGNMENT_ROS_CAMERA_CONVERSION_H
#define ROAM_ALIGNMENT_ROS_CAMERA_CONVERSION_H

// sensor_msgs/Image and CameraInfo into the aligner's plain types; bad messages are
// std::invalid_argument whose text says what is wrong, for the nodelet's log.

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include "roam_alignment/grey_image.h"
#include "roam_alignment/tag_detector.h"

namespace roam {

/// mono8 / rgb8 / bgr8 / rgba8 / bgra8 to grey; other encodings throw.
alignment::GreyImage greyFromImage(const sensor_msgs::Image& image);

/// fx, fy, cx, cy from K; throws for a zero or non-finite K. Distortion is not
/// modelled: the image must be rectified (see hasDistortion).
alignment::PinholeIntrinsics intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info);

/// Any non-zero D coefficient: the raw image of a distorted lens.
bool hasDistortion(const sensor_msgs::CameraInfo& info);

}  // namespace roam

#endif
