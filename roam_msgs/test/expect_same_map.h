// Field-by-field comparison of two roam::SemanticOctomap, shared by the tests.
#pragma once

#include <roam/SemanticOctomap.h>

#include <gtest/gtest.h>

// header.seq is left out: roscpp overwrites it on publish. Compare it where it must hold.
inline void expectSameMap(const roam::SemanticOctomap& a, const roam::SemanticOctomap& b) {
  EXPECT_EQ(a.header.stamp, b.header.stamp);
  EXPECT_EQ(a.header.frame_id, b.header.frame_id);
  EXPECT_EQ(a.robot_id, b.robot_id);
  EXPECT_EQ(a.map_version, b.map_version);
  EXPECT_EQ(a.resolution, b.resolution);  // bit-exact: float64 on the wire
  EXPECT_EQ(a.num_stored_classes, b.num_stored_classes);
  EXPECT_EQ(a.codec, b.codec);
  EXPECT_EQ(a.is_delta, b.is_delta);
  EXPECT_EQ(a.is_predicted, b.is_predicted);
  EXPECT_EQ(a.uncompressed_size, b.uncompressed_size);
  ASSERT_EQ(a.data.size(), b.data.size());
  EXPECT_TRUE(a.data == b.data);
}
