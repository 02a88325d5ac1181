// PointCloud2 <-> LabelledCloud (roam/SemanticMapping's input): what fromPointCloud2
// reads back and which clouds it refuses; surfacePointsFromPointCloud2 (roam/PathFollower's
// obstacle_cloud) the same for the surface points alone.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "semantic_octomap/ros/cloud_conversion.h"

namespace roam {
namespace {

sensor_msgs::PointCloud2 sampleCloud() {
  LabelledCloud cloud;
  cloud.push_back({1.0f, 2.0f, 3.0f}, 2, {10, 20, 30});
  cloud.push_back({-1.0f, 0.5f, 0.0f}, 7, {200, 0, 255});
  return toPointCloud2(cloud, std_msgs::Header());
}

sensor_msgs::PointField& field(sensor_msgs::PointCloud2& msg, const std::string& name) {
  for (sensor_msgs::PointField& f : msg.fields)
    if (f.name == name) return f;
  throw std::logic_error("no field " + name);
}

TEST(CloudConversion, ReadsBackPointsLabelsAndColours) {
  const LabelledCloud back = fromPointCloud2(sampleCloud());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.points[1].x(), -1.0f);
  EXPECT_EQ(back.points[0].z(), 3.0f);
  EXPECT_EQ(back.labels[1], 7);
  ASSERT_EQ(back.colours.size(), 2u);
  EXPECT_EQ(back.colours[1].r, 200);
  EXPECT_EQ(back.colours[0].b, 30);
}

TEST(CloudConversion, SurfacePointsNeedNoLabel) {
  sensor_msgs::PointCloud2 msg = sampleCloud();
  field(msg, "label").name = "intensity";
  EXPECT_THROW(fromPointCloud2(msg), std::invalid_argument);
  const std::vector<octomap::point3d> points = surfacePointsFromPointCloud2(msg);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].y(), 2.0f);
  EXPECT_EQ(points[1].x(), -1.0f);
  EXPECT_EQ(points[1].z(), 0.0f);
}

TEST(CloudConversion, SurfacePointsLeaveOutTheEndsOfFreeRays) {
  LabelledCloud cloud;
  cloud.push_back({1.0f, 0.0f, 0.5f}, 2, {0, 0, 0});
  cloud.push_back({10.0f, 0.0f, 0.5f}, kFreeClassId, {0, 0, 0});  // no return within range
  cloud.push_back({0.0f, 3.0f, 0.5f}, 7, {0, 0, 0});
  const std::vector<octomap::point3d> points = surfacePointsFromPointCloud2(toPointCloud2(cloud, std_msgs::Header()));
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].x(), 1.0f);
  EXPECT_EQ(points[1].y(), 3.0f);
}

TEST(CloudConversion, SurfacePointsRefuseWhatTheLabelledReaderRefuses) {
  sensor_msgs::PointCloud2 short_data = sampleCloud();
  short_data.data.resize(short_data.data.size() - 1);
  sensor_msgs::PointCloud2 integer_x = sampleCloud();
  field(integer_x, "x").datatype = sensor_msgs::PointField::INT32;
  sensor_msgs::PointCloud2 no_z = sampleCloud();
  field(no_z, "z").name = "w";
  sensor_msgs::PointCloud2 beyond = sampleCloud();
  field(beyond, "y").offset = 18;
  sensor_msgs::PointCloud2 big_endian = sampleCloud();
  big_endian.is_bigendian = true;
  sensor_msgs::PointCloud2 real_label = sampleCloud();
  field(real_label, "label").datatype = sensor_msgs::PointField::FLOAT32;
  for (const sensor_msgs::PointCloud2& bad : {short_data, integer_x, no_z, beyond, big_endian, real_label}) {
    EXPECT_THROW(surfacePointsFromPointCloud2(bad), std::invalid_argument);
    EXPECT_THROW(fromPointCloud2(bad), std::invalid_argument);
  }
}

// Found by scripts/fuzz cloud_conversion: offset + 4 wrapped around in 32 bits, so an
// rgb offset near 2^32 passed the point_step check and the colour was read 4 GB away.
TEST(CloudConversion, RefusesFieldsBeyondThePointWhateverTheirOffset) {
  for (const char* name : {"x", "label", "rgb"}) {
    for (const uint32_t offset : {19u, 20u, std::numeric_limits<uint32_t>::max() - 1}) {
      sensor_msgs::PointCloud2 msg = sampleCloud();
      field(msg, name).offset = offset;
      EXPECT_THROW(fromPointCloud2(msg), std::invalid_argument) << name << " at " << offset;
    }
  }
}

// Found by scripts/fuzz cloud_conversion (a 10 s "slow unit"): a cloud of width 0 and
// 2^32 - 1 rows passes every size check, and was walked row by row.
TEST(CloudConversion, EmptyCloudsOfAnyShapeAreEmpty) {
  for (const auto& [width, height] : {std::pair<uint32_t, uint32_t>{0, std::numeric_limits<uint32_t>::max()},
                                       std::pair<uint32_t, uint32_t>{std::numeric_limits<uint32_t>::max(), 0}}) {
    sensor_msgs::PointCloud2 msg = sampleCloud();
    msg.width = width;
    msg.height = height;
    msg.row_step = width == 0 ? 0 : msg.row_step;
    msg.data.clear();
    if (width != 0) {
      EXPECT_THROW(fromPointCloud2(msg), std::invalid_argument);  // row_step < width x point_step
      continue;
    }
    const LabelledCloud back = fromPointCloud2(msg);
    EXPECT_EQ(back.size(), 0u);
    EXPECT_TRUE(surfacePointsFromPointCloud2(msg).empty());
  }
}

}  // namespace
}  // namespace roam
