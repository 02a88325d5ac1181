// roam/Consensus's messages (consensus_messages.h), without a roscore: a team plan's
// float32 poses and a predicted map delta's flag survive the conversion and the wire,
// and malformed plans are refused.
#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "consensus_test_maps.h"
#include "roam_consensus/ros/consensus_messages.h"
#include "roam_consensus/team_mean_map.h"

namespace roam {
namespace {

TeamPlan curvedPlan() {
  TeamPlan plan(3, 5);
  for (size_t i = 0; i < plan.poses().size(); ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(-48.3 + 7.1 * i, 49.9 - 3.3 * i, 0.01 * i);
    pose.linear() = (Eigen::AngleAxisd(0.7 * i - 3.0, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    plan.poses()[i] = pose;
  }
  return plan;
}

TEST(ConsensusMessages, APlanRoundTripsToFloatPrecisionIn28BytesAPose) {
  const TeamPlan plan = curvedPlan();
  const roam::TeamPlanMessage msg = planToMsg(plan, "robot2", 4, 7);
  EXPECT_EQ(msg.round, 4u);
  EXPECT_EQ(msg.iteration, 7u);
  ASSERT_EQ(msg.poses.size(), 15u * 7u);
  EXPECT_EQ(ros::serialization::serializationLength(msg.poses), 4u + 15u * 28u);
  const TeamPlan back = planFromMsg(msg, 3, 5);
  for (size_t i = 0; i < plan.poses().size(); ++i) {
    // float32 at 50 m: 4 um; a unit quaternion's components: 6e-8.
    EXPECT_LT((back.poses()[i].translation() - plan.poses()[i].translation()).norm(), 1e-5) << "pose " << i;
    EXPECT_LT((back.poses()[i].linear() - plan.poses()[i].linear()).norm(), 1e-6) << "pose " << i;
  }
}

TEST(ConsensusMessages, MalformedPlansAreRefused) {
  const roam::TeamPlanMessage good = planToMsg(curvedPlan(), "robot2", 4, 7);
  EXPECT_NO_THROW(planFromMsg(good, 3, 5));
  EXPECT_THROW(planFromMsg(good, 2, 5), std::runtime_error);  // another team size
  roam::TeamPlanMessage short_of_values = good;
  short_of_values.poses.pop_back();
  EXPECT_THROW(planFromMsg(short_of_values, 3, 5), std::runtime_error);
  roam::TeamPlanMessage not_finite = good;
  not_finite.poses[8] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(planFromMsg(not_finite, 3, 5), std::runtime_error);
  roam::TeamPlanMessage long_quaternion = good;
  for (int k = 3; k < 7; ++k) long_quaternion.poses[7 * 2 + k] *= 2.0f;
  EXPECT_THROW(planFromMsg(long_quaternion, 3, 5), std::runtime_error);
  roam::TeamPlanMessage round_zero = good;
  round_zero.round = 0;
  EXPECT_THROW(planFromMsg(round_zero, 3, 5), std::runtime_error);
}

TEST(ConsensusMessages, AMapMessageSaysWhetherItIsPredicted) {
  const SemanticOcTreeOptions options = test_maps::mapOptions();
  SemanticOcTree map(options);
  test_maps::apply(test_maps::observeBox(map, 0.0, 0.0, 1.0, 1.0, 1), map);
  MapSender sender(options);
  const MapRounds rounds(5.0, 2.5);
  const roam::SemanticOctomap full = mapToMsg(sender.encode(map), options, "robot1", rounds, 3);
  EXPECT_FALSE(full.is_delta);
  EXPECT_FALSE(full.is_predicted);
  test_maps::apply(test_maps::observeBox(map, 1.0, 0.0, 2.0, 1.0, 2), map);
  const TeamMeanMap mean(3, {&sender.receiversCopy()}, options);
  const roam::SemanticOctomap delta = mapToMsg(sender.encode(map, &mean), options, "robot1", rounds, 4);
  EXPECT_TRUE(delta.is_delta);
  EXPECT_TRUE(delta.is_predicted);
  EXPECT_EQ(mapRoundFromMsg(delta, rounds), 4);
}

}  // namespace
}  // namespace roam
