// World-frame alignment end to end on rendered images: a robot whose odom frame is
// off from the world by a known transform sees the tag, and TagAligner recovers that
// transform from N sightings; the wrong id, a second copy of the tag and inconsistent
// sightings give no alignment.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rendered_tag_scene.h"
#include "roam_alignment/tag_aligner.h"
#include "roam_alignment/world_alignment.h"

namespace roam {
namespace alignment {
namespace {

using test::angleBetween;
using test::kDeg;
using test::kPi;
using test::TagScene;

Eigen::Isometry3d planar(double x, double y, double yaw) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.translation() = Eigen::Vector3d(x, y, 0);
  return p;
}

TagAlignerOptions optionsFor(const TagScene& scene, int n) {
  TagAlignerOptions o;
  o.tag_id = scene.id;
  o.tag_size = scene.size;
  o.world_T_tag = scene.worldTTag();
  o.averaging.num_samples = n;
  return o;
}

TEST(UprightTagPose, MatchesTheFrameOfATagOnAWallFacingMinusX) {
  // roam_sim's test_tag_detection hangs its tag this way by hand: x = world -y,
  // y = world -z, z = world +x (into the x = 5 wall).
  const Eigen::Isometry3d t = uprightTagPose(5.0, 0.3, 1.2, kPi);
  EXPECT_LT((t.linear().col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  EXPECT_LT((t.linear().col(1) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT((t.linear().col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((t.translation() - Eigen::Vector3d(5.0, 0.3, 1.2)).norm(), 1e-12);
}

TEST(WorldTOdom, ComposesTheChainExactly) {
  const Eigen::Isometry3d world_T_tag = uprightTagPose(2, 1, 0.5, 0.3);
  const Eigen::Isometry3d world_T_odom = planar(-1.0, 0.5, 0.7);
  const Eigen::Isometry3d odom_T_camera = planar(0.4, -0.2, -0.1) * uprightTagPose(0.2, 0, 0.5, 0.0).inverse();
  const Eigen::Isometry3d camera_T_tag = (world_T_odom * odom_T_camera).inverse() * world_T_tag;
  EXPECT_LT((worldTOdom(world_T_tag, camera_T_tag, odom_T_camera).matrix() - world_T_odom.matrix()).norm(), 1e-12);
}

// A robot whose odom frame is off from the world: its camera's pose in odom is what
// tf gives the aligner; the image is rendered from the true camera pose in the world.
struct Robot {
  Eigen::Isometry3d world_T_odom = planar(0.8, -1.3, 0.6);
  Eigen::Isometry3d odom_T_camera(const Eigen::Isometry3d& world_T_camera) const {
    return world_T_odom.inverse() * world_T_camera;
  }
};

TEST(TagAligner, RecoversTheOdomOffsetFromNSightingsWhileTheRobotMoves) {
  const TagScene scene;
  const Robot robot;
  TagAligner aligner(optionsFor(scene, 4));
  const double yaws_deg[] = {-10, -5, 0, 5};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Isometry3d world_T_camera = scene.viewFrom(1.5 + 0.1 * i, yaws_deg[i] * kDeg);
    AlignmentStep step = aligner.find(scene.greyFrom(world_T_camera, i), scene.intrinsics());
    ASSERT_EQ(step.outcome, AlignmentStep::kCollecting);
    ASSERT_TRUE(step.detection);
    EXPECT_TRUE(step.other_ids.empty());
    aligner.add(step, robot.odom_T_camera(world_T_camera));
    EXPECT_EQ(step.samples, static_cast<size_t>(i + 1));
    EXPECT_EQ(step.outcome, i < 3 ? AlignmentStep::kCollecting : AlignmentStep::kAligned);
  }
  ASSERT_TRUE(aligner.worldTOdom());
  const Eigen::Isometry3d estimate = *aligner.worldTOdom();
  EXPECT_LT((estimate.translation() - robot.world_T_odom.translation()).norm(), 0.02)
      << estimate.translation().transpose();
  EXPECT_LT(angleBetween(estimate, robot.world_T_odom), 1.0 * kDeg);

  aligner.reset();
  EXPECT_FALSE(aligner.worldTOdom());
}

TEST(TagAligner, AnotherIdIsReportedAndNotUsed) {
  TagScene scene;
  scene.id = 8;
  TagAlignerOptions options = optionsFor(scene, 1);
  options.tag_id = 7;
  TagAligner aligner(options);
  const AlignmentStep step = aligner.find(scene.greyFrom(scene.viewFrom(1.5, 0)), scene.intrinsics());
  EXPECT_EQ(step.outcome, AlignmentStep::kNoTag);
  EXPECT_FALSE(step.detection);
  EXPECT_EQ(step.other_ids, std::vector<int>{8});
}

TEST(TagAligner, TwoCopiesOfTheTagAreNotUsed) {
  const TagScene scene;
  TagAligner aligner(optionsFor(scene, 1));
  const AlignmentStep step = aligner.find(
      scene.greyFrom(scene.viewFrom(2.0, 0), 3, Eigen::Vector3d(0, -0.7, 0)), scene.intrinsics());
  EXPECT_EQ(step.copies, 2);
  EXPECT_FALSE(step.detection);
  EXPECT_EQ(step.outcome, AlignmentStep::kNoTag);
}

TEST(TagAligner, InconsistentSightingsGiveNoAlignment) {
  // The odom frame jumps by 20 cm between the sightings (a tf glitch, a slipping wheel):
  // the world -> odom estimates disagree and nothing is published.
  const TagScene scene;
  Robot robot;
  TagAligner aligner(optionsFor(scene, 3));
  for (int i = 0; i < 3; ++i) {
    const Eigen::Isometry3d world_T_camera = scene.viewFrom(1.5, 0.0);
    AlignmentStep step = aligner.find(scene.greyFrom(world_T_camera, i), scene.intrinsics());
    ASSERT_TRUE(step.detection);
    Eigen::Isometry3d believed = robot.odom_T_camera(world_T_camera);
    believed.translation().x() += (i == 1) ? 0.2 : 0.0;
    aligner.add(step, believed);
    EXPECT_NE(step.outcome, AlignmentStep::kAligned);
    if (i == 2) {
      EXPECT_EQ(step.outcome, AlignmentStep::kInconsistent);
      EXPECT_GT(step.spread.position, 0.1);
    }
  }
  EXPECT_FALSE(aligner.worldTOdom());
}

TEST(TagAligner, NoTagAndBadOptions) {
  const TagScene scene;
  TagAligner aligner(optionsFor(scene, 2));
  const Eigen::Vector3d eye = scene.tag_centre - Eigen::Vector3d(1.5, 0, 0);
  AlignmentStep step = aligner.find(scene.greyFrom(test::lookAt(eye, eye - Eigen::Vector3d(1, 0, 0))),
                                    scene.intrinsics());
  EXPECT_EQ(step.outcome, AlignmentStep::kNoTag);
  EXPECT_THROW(aligner.add(step, Eigen::Isometry3d::Identity()), std::invalid_argument);

  TagAlignerOptions bad = optionsFor(scene, 2);
  bad.tag_id = -1;
  EXPECT_THROW(TagAligner{bad}, std::invalid_argument);
  bad = optionsFor(scene, 2);
  bad.tag_size = 0;
  EXPECT_THROW(TagAligner{bad}, std::invalid_argument);
  bad = optionsFor(scene, 2);
  bad.detector.family = "nope";
  EXPECT_THROW(TagAligner{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace alignment
}  // namespace roam
