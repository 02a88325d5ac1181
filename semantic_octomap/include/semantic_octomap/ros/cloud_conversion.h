#ifndef SEMANTIC_OCTOMAP_ROS_CLOUD_CONVERSION_H
#define SEMANTIC_OCTOMAP_ROS_CLOUD_CONVERSION_H

#include <sensor_msgs/PointCloud2.h>

#include <vector>

#include "semantic_octomap/labelled_cloud.h"

namespace roam {

/// sensor_msgs/PointCloud2 with fields x y z (float32), rgb (float32 packed as PCL
/// does: 0x00RRGGBB) and label (uint16), unorganised (height 1).
sensor_msgs::PointCloud2 toPointCloud2(const LabelledCloud& cloud, const std_msgs::Header& header);

/// Reads x, y, z (float32 or float64), label (any integer type; negative values and values above 65535
/// become 65535, which no palette holds) and, when present, rgb (float32 or uint32).
/// Throws std::invalid_argument naming what is wrong: a missing or mistyped field,
/// a big-endian cloud, or sizes (point_step, row_step, data) that do not agree.
LabelledCloud fromPointCloud2(const sensor_msgs::PointCloud2& msg);

/// The points (x, y, z as above) that are surfaces, of any cloud: all of an unlabelled
/// one (a depth camera's), those of a labelled one whose label is not kFreeClassId (0: a
/// free ray's end, roam/SemanticCloud's pixels without a return). Throws
/// std::invalid_argument like fromPointCloud2 (a label field, when present, must be an
/// integer).
std::vector<octomap::point3d> surfacePointsFromPointCloud2(const sensor_msgs::PointCloud2& msg);

}  // namespace roam

#endif
