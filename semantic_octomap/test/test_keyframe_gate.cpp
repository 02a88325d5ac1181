#include "semantic_octomap/keyframe_gate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace roam {
namespace {

Eigen::Isometry3d pose(double x, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, 0.0, 0.5);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

TEST(KeyframeGate, DisabledAcceptsEveryCloud) {
  KeyframeGate gate;
  EXPECT_FALSE(gate.options().enabled());
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(gate.accept(pose(0.0, 0.0)));
}

TEST(KeyframeGate, AStandingSensorGivesOneKeyframe) {
  KeyframeGate gate({0.1, 0.1});
  EXPECT_TRUE(gate.accept(pose(1.0, 0.3)));
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(gate.accept(pose(1.0 + 1e-4 * i, 0.3))) << i;
}

TEST(KeyframeGate, MeasuresFromTheLastKeyframeNotTheLastCloud) {
  // 4 cm steps: every third cloud is 0.12 m from the keyframe before it.
  KeyframeGate gate({0.1, 0.0});
  int keyframes = 0;
  for (int i = 0; i <= 30; ++i) keyframes += gate.accept(pose(0.04 * i, 0.0));
  EXPECT_EQ(keyframes, 11);
}

TEST(KeyframeGate, TurningOnTheSpotMakesKeyframes) {
  KeyframeGate gate({0.1, 0.2});
  EXPECT_TRUE(gate.accept(pose(0.0, 0.0)));
  EXPECT_FALSE(gate.accept(pose(0.0, 0.15)));
  EXPECT_TRUE(gate.accept(pose(0.0, 0.21)));
  // Across +-pi the angle is the short way round.
  KeyframeGate wrap({0.0, 0.2});
  EXPECT_TRUE(wrap.accept(pose(0.0, M_PI - 0.05)));
  EXPECT_FALSE(wrap.accept(pose(0.0, -M_PI + 0.05)));
  EXPECT_TRUE(wrap.accept(pose(0.0, -M_PI + 0.2)));
}

TEST(KeyframeGate, ATranslationOnlyGateIgnoresTurns) {
  KeyframeGate gate({0.1, 0.0});
  EXPECT_TRUE(gate.accept(pose(0.0, 0.0)));
  EXPECT_FALSE(gate.accept(pose(0.0, 2.0)));
  EXPECT_TRUE(gate.accept(pose(0.1, 2.0)));
}

TEST(KeyframeGate, ResetMakesTheNextCloudAKeyframe) {
  KeyframeGate gate({0.1, 0.1});
  EXPECT_TRUE(gate.accept(pose(0.0, 0.0)));
  EXPECT_FALSE(gate.accept(pose(0.0, 0.0)));
  gate.reset();
  EXPECT_TRUE(gate.accept(pose(0.0, 0.0)));
}

TEST(KeyframeGate, RejectsBadOptions) {
  EXPECT_THROW(KeyframeGate({-0.1, 0.0}), std::invalid_argument);
  EXPECT_THROW(KeyframeGate({NAN, 0.0}), std::invalid_argument);
  EXPECT_THROW(KeyframeGate({0.0, 4.0}), std::invalid_argument);
  EXPECT_THROW(KeyframeGate({0.0, NAN}), std::invalid_argument);
}

}  // namespace
}  // namespace roam
