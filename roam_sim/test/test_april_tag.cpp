#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "roam_sim/april_tag.h"

namespace roam {
namespace sim {
namespace {

// A tag in the z = 0 plane of the world with its printed face up (tag z into the
// tag = world -z), rotated so that the tag's x is world x and its y world -y.
Eigen::Isometry3d faceUp(const Eigen::Vector3d& centre) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  T.translation() = centre;
  return T;
}

TEST(AprilTagPlacement, PatternEqualsLibapriltagsOwnRendering) {
  apriltag_family_t* family = tag36h11_create();
  for (const int id : {0, 1, 42, 300, 586}) {
    const AprilTagPlacement tag(id, 0.2, Eigen::Isometry3d::Identity(), 1);
    image_u8_t* reference = apriltag_to_image(family, id);
    ASSERT_EQ(tag.patternWidth(), reference->width);
    ASSERT_EQ(tag.patternWidth(), reference->height);
    for (int row = 0; row < reference->height; ++row)
      for (int col = 0; col < reference->width; ++col)
        EXPECT_EQ(tag.cellIsWhite(row, col), reference->buf[row * reference->stride + col] > 127)
            << "id " << id << " cell (" << row << ", " << col << ")";
    // apriltag_to_image() allocates with malloc and Debian exports no image_u8_destroy.
    free(reference->buf);
    free(reference);
  }
  tag36h11_destroy(family);
}

TEST(AprilTagPlacement, BorderAndMarginSitWhereTheTagSizeSaysAndTheCodeInside) {
  const AprilTagPlacement tag(7, 0.2, Eigen::Isometry3d::Identity(), 1);
  EXPECT_EQ(tag.patternWidth(), 10);
  EXPECT_EQ(tag.borderWidth(), 8);
  int white_inside = 0;
  for (int i = 0; i < 10; ++i) {
    EXPECT_TRUE(tag.cellIsWhite(0, i) && tag.cellIsWhite(9, i) && tag.cellIsWhite(i, 0) && tag.cellIsWhite(i, 9));
    if (i >= 1 && i <= 8) {
      EXPECT_TRUE(!tag.cellIsWhite(1, i) && !tag.cellIsWhite(8, i) && !tag.cellIsWhite(i, 1) && !tag.cellIsWhite(i, 8));
    }
  }
  for (int row = 2; row < 8; ++row)
    for (int col = 2; col < 8; ++col) white_inside += tag.cellIsWhite(row, col);
  EXPECT_GT(white_inside, 0);
  EXPECT_LT(white_inside, 36);
}

TEST(AprilTagPlacement, RayHitsTheFaceAtItsRangeAndSamplesTheRightCell) {
  const double size = 0.8;  // cells of 0.1 m; the pattern spans +-0.5 m
  const AprilTagPlacement tag(42, size, faceUp(Eigen::Vector3d(1, 2, 0)), 5);
  const Eigen::Vector3d down(0, 0, -1);
  // Straight down onto the centre of cell (row, col): tag x = world x, tag y = world -y.
  for (int row = 0; row < 10; ++row) {
    for (int col = 0; col < 10; ++col) {
      const Eigen::Vector3d above(1 + (col - 4.5) * 0.1, 2 - (row - 4.5) * 0.1, 3);
      const std::optional<TagHit> hit = tag.intersect(above, down, 10);
      ASSERT_TRUE(hit);
      EXPECT_DOUBLE_EQ(hit->range, 3.0);
      EXPECT_EQ(hit->white, tag.cellIsWhite(row, col)) << row << ", " << col;
      EXPECT_TRUE(hit->normal.isApprox(Eigen::Vector3d::UnitZ()));
    }
  }
  // An oblique ray reaches the face at range = height / cos(angle), here in the centre
  // of cell (5, 5) at world (1.05, 1.95, 0).
  const Eigen::Vector3d oblique = Eigen::Vector3d(0.6, 0, -0.8);
  const std::optional<TagHit> hit = tag.intersect(Eigen::Vector3d(1.05 - 0.75, 1.95, 1), oblique, 10);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range, 1.25, 1e-12);
  EXPECT_EQ(hit->white, tag.cellIsWhite(5, 5));
}

TEST(AprilTagPlacement, MissesOutsideThePatternFromBehindAndBeyondRange) {
  const AprilTagPlacement tag(42, 0.8, faceUp(Eigen::Vector3d(1, 2, 0)), 5);
  const Eigen::Vector3d down(0, 0, -1);
  EXPECT_TRUE(tag.intersect(Eigen::Vector3d(1.49, 2, 3), down, 10));   // white margin, inside
  EXPECT_FALSE(tag.intersect(Eigen::Vector3d(1.51, 2, 3), down, 10));  // just outside the margin
  EXPECT_FALSE(tag.intersect(Eigen::Vector3d(1, 2, -3), -down, 10));   // from behind
  EXPECT_FALSE(tag.intersect(Eigen::Vector3d(1, 2, 3), -down, 10));    // looking away
  EXPECT_FALSE(tag.intersect(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d::UnitX(), 10));  // parallel
  EXPECT_FALSE(tag.intersect(Eigen::Vector3d(1, 2, 3), down, 2.9));    // too far
}

TEST(AprilTagPlacement, RejectsUnknownIdsSizesAndTheFreeClass) {
  EXPECT_THROW(AprilTagPlacement(587, 0.2, Eigen::Isometry3d::Identity(), 1), std::invalid_argument);
  EXPECT_THROW(AprilTagPlacement(-1, 0.2, Eigen::Isometry3d::Identity(), 1), std::invalid_argument);
  EXPECT_THROW(AprilTagPlacement(0, 0.0, Eigen::Isometry3d::Identity(), 1), std::invalid_argument);
  EXPECT_THROW(AprilTagPlacement(0, 0.2, Eigen::Isometry3d::Identity(), 0), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace roam
