// libapriltag on images rendered by roam_sim's camera: the configured tag is found at
// its id and its camera_T_tag matches the pose the image was rendered from; images
// without that tag (none, another family, degenerate) give no detection; bad input
// throws instead of reaching libapriltag.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "rendered_tag_scene.h"
#include "roam_alignment/tag_detector.h"

namespace roam {
namespace alignment {
namespace {

using test::angleBetween;
using test::kDeg;
using test::TagScene;

constexpr double kMaxPositionError = 0.02;  // [m]
constexpr double kMaxAngleError = 1.0 * kDeg;

// Renders the scene from a camera `distance` m from the tag, `yaw_deg` to its side,
// and checks the one detection against the pose the image was rendered from.
void expectDetectedAtTruePose(TagDetector& detector, const TagScene& scene, double distance, double yaw_deg,
                              double max_angle_error) {
  SCOPED_TRACE(::testing::Message() << distance << " m, " << yaw_deg << " deg to the side");
  const Eigen::Isometry3d world_T_camera = scene.viewFrom(distance, yaw_deg * kDeg);
  const std::vector<TagDetection> found =
      detector.detect(scene.greyFrom(world_T_camera), scene.intrinsics(), scene.size);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].id, scene.id);
  EXPECT_EQ(found[0].hamming, 0);
  const Eigen::Isometry3d truth = world_T_camera.inverse() * scene.worldTTag();
  EXPECT_LT((found[0].camera_T_tag.translation() - truth.translation()).norm(), kMaxPositionError)
      << "true " << truth.translation().transpose() << ", detected " << found[0].camera_T_tag.translation().transpose();
  EXPECT_LT(angleBetween(found[0].camera_T_tag, truth), max_angle_error)
      << angleBetween(found[0].camera_T_tag, truth) / kDeg << " deg";
}

TEST(TagDetector, FindsTheTagAtItsPoseFromViewsOneToTwoMetresObliqueOrNear) {
  // 640 x 480 at 87 deg (fx 337 px): the 0.4 m tag spans 67-135 px.
  const TagScene scene;
  TagDetector detector(TagDetectorOptions{});
  expectDetectedAtTruePose(detector, scene, 1.0, 0.0, kMaxAngleError);
  for (const double distance : {1.0, 1.5, 2.0})
    for (const double yaw_deg : {-30.0, 15.0, 30.0})
      expectDetectedAtTruePose(detector, scene, distance, yaw_deg, kMaxAngleError);
}

TEST(TagDetector, HeadOnFromAfarTheTiltIsLeastCertain) {
  // Seen head-on, a small tilt of the tag barely moves its corners (the classic planar
  // pose ambiguity): the corner fit's sub-pixel error shows as 1.4 deg at 1.5 m and
  // 1.8 deg at 2 m (100 and 67 px) here, while the position stays within 2 cm. This is
  // why roam/AprilTagAligner's test looks at the tag from the side.
  const TagScene scene;
  TagDetector detector(TagDetectorOptions{});
  for (const double distance : {1.5, 2.0}) expectDetectedAtTruePose(detector, scene, distance, 0.0, 2.0 * kDeg);
}

TEST(TagDetector, TheTagSizeScalesThePosition) {
  // A detector told the tag is twice its size sees it twice as far away: the size is
  // what turns the image into metres, and a wrong one must show in the pose.
  const TagScene scene;
  TagDetector detector(TagDetectorOptions{});
  const Eigen::Isometry3d world_T_camera = scene.viewFrom(1.5, 0.0);
  const GreyImage grey = scene.greyFrom(world_T_camera);
  const std::vector<TagDetection> right = detector.detect(grey, scene.intrinsics(), scene.size);
  const std::vector<TagDetection> doubled = detector.detect(grey, scene.intrinsics(), 2 * scene.size);
  ASSERT_EQ(right.size(), 1u);
  ASSERT_EQ(doubled.size(), 1u);
  EXPECT_NEAR(doubled[0].camera_T_tag.translation().norm(), 2 * right[0].camera_T_tag.translation().norm(), 1e-6);
}

TEST(TagDetector, NoTagInViewGivesNoDetection) {
  const TagScene scene;
  TagDetector detector(TagDetectorOptions{});
  const Eigen::Vector3d eye = scene.tag_centre - Eigen::Vector3d(1.5, 0, 0);
  const Eigen::Isometry3d looking_away = test::lookAt(eye, eye - Eigen::Vector3d(1, 0, 0));
  EXPECT_TRUE(detector.detect(scene.greyFrom(looking_away), scene.intrinsics(), scene.size).empty());
}

TEST(TagDetector, AnotherFamilyDoesNotDecodeTheTag) {
  const TagScene scene;
  TagDetectorOptions options;
  options.family = "tag25h9";
  TagDetector detector(options);
  EXPECT_TRUE(detector.detect(scene.greyFrom(scene.viewFrom(1.5, 0.0)), scene.intrinsics(), scene.size).empty());
}

TEST(TagDetector, DegenerateImagesGiveNoDetection) {
  TagDetector detector(TagDetectorOptions{});
  const PinholeIntrinsics intrinsics{300, 300, 160, 120};
  for (const uint8_t value : {0, 128, 255}) {
    GreyImage flat{320, 240, std::vector<uint8_t>(320 * 240, value)};
    EXPECT_TRUE(detector.detect(flat, intrinsics, 0.3).empty()) << "flat grey " << int(value);
  }
  GreyImage one_pixel{1, 1, {200}};
  EXPECT_TRUE(detector.detect(one_pixel, intrinsics, 0.3).empty());
  GreyImage one_row{640, 1, std::vector<uint8_t>(640, 0)};
  EXPECT_TRUE(detector.detect(one_row, intrinsics, 0.3).empty());
  GreyImage two_rows{640, 2, std::vector<uint8_t>(1280, 255)};
  EXPECT_TRUE(detector.detect(two_rows, intrinsics, 0.3).empty());
  // Decimated 4 times, an 8 x 8 image would be 2 x 2.
  TagDetectorOptions decimated;
  decimated.quad_decimate = 4.0;
  TagDetector coarse(decimated);
  GreyImage small{8, 8, std::vector<uint8_t>(64, 30)};
  EXPECT_TRUE(coarse.detect(small, intrinsics, 0.3).empty());
}

TEST(TagDetector, BadInputThrows) {
  TagDetector detector(TagDetectorOptions{});
  const PinholeIntrinsics good{300, 300, 160, 120};
  GreyImage image{320, 240, std::vector<uint8_t>(320 * 240, 100)};
  GreyImage short_pixels{320, 240, std::vector<uint8_t>(100, 100)};
  GreyImage empty;
  EXPECT_THROW(detector.detect(short_pixels, good, 0.3), std::invalid_argument);
  EXPECT_THROW(detector.detect(empty, good, 0.3), std::invalid_argument);
  EXPECT_THROW(detector.detect(image, PinholeIntrinsics{0, 300, 160, 120}, 0.3), std::invalid_argument);
  EXPECT_THROW(detector.detect(image, PinholeIntrinsics{300, 300, NAN, 120}, 0.3), std::invalid_argument);
  EXPECT_THROW(detector.detect(image, good, 0.0), std::invalid_argument);
  EXPECT_THROW(detector.detect(image, good, -0.3), std::invalid_argument);
}

TEST(TagDetector, OptionsAreChecked) {
  TagDetectorOptions options;
  options.family = "tag99h99";
  EXPECT_THROW(TagDetector{options}, std::invalid_argument);
  options = {};
  options.max_hamming = 3;
  EXPECT_THROW(TagDetector{options}, std::invalid_argument);
  options = {};
  options.quad_decimate = 0.5;
  EXPECT_THROW(TagDetector{options}, std::invalid_argument);
  options = {};
  options.threads = 0;
  EXPECT_THROW(TagDetector{options}, std::invalid_argument);
  const std::vector<std::string> families = knownTagFamilies();
  EXPECT_NE(std::find(families.begin(), families.end(), "tag36h11"), families.end());
}

TEST(GreyImage, ColourLayoutsGiveTheSameLuma) {
  // One pixel (R, G, B) = (200, 100, 50) in every layout, with row padding.
  const uint8_t rgb[] = {200, 100, 50, 0, 0}, bgr[] = {50, 100, 200, 0, 0}, rgba[] = {200, 100, 50, 255, 0},
                bgra[] = {50, 100, 200, 255, 0};
  const uint8_t expected = (299 * 200 + 587 * 100 + 114 * 50 + 500) / 1000;
  EXPECT_EQ(toGrey(rgb, 5, 1, 1, 5, PixelFormat::kRgb8).pixels[0], expected);
  EXPECT_EQ(toGrey(bgr, 5, 1, 1, 5, PixelFormat::kBgr8).pixels[0], expected);
  EXPECT_EQ(toGrey(rgba, 5, 1, 1, 5, PixelFormat::kRgba8).pixels[0], expected);
  EXPECT_EQ(toGrey(bgra, 5, 1, 1, 5, PixelFormat::kBgra8).pixels[0], expected);
  const uint8_t mono[] = {17, 99, 33, 44};  // 2 x 2, step 2
  EXPECT_EQ(toGrey(mono, 4, 2, 2, 2, PixelFormat::kMono8).pixels, (std::vector<uint8_t>{17, 99, 33, 44}));
}

TEST(GreyImage, EncodingsAndBadBuffers) {
  EXPECT_EQ(pixelFormatFromEncoding("rgb8"), PixelFormat::kRgb8);
  EXPECT_EQ(pixelFormatFromEncoding("bgra8"), PixelFormat::kBgra8);
  EXPECT_FALSE(pixelFormatFromEncoding("32FC1"));
  EXPECT_FALSE(pixelFormatFromEncoding("mono16"));
  const std::vector<uint8_t> data(12, 0);
  EXPECT_THROW(toGrey(data.data(), data.size(), 2, 2, 5, PixelFormat::kRgb8), std::invalid_argument);  // step < row
  EXPECT_THROW(toGrey(data.data(), data.size(), 2, 3, 6, PixelFormat::kRgb8), std::invalid_argument);  // short
  EXPECT_THROW(toGrey(data.data(), data.size(), 0, 2, 6, PixelFormat::kRgb8), std::invalid_argument);
}

}  // namespace
}  // namespace alignment
}  // namespace roam
