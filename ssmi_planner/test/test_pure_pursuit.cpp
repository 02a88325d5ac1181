// Pure pursuit in closed loop with an ideal unicycle: paths are followed closely, the
// goal is reached and the robot stops; look-arounds turn a full circle.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ssmi_planner/pure_pursuit.h"

namespace roam {
namespace {

struct DriveResult {
  PlanarPose end;
  double max_deviation = 0.0;  ///< from the polyline of the path
  double turned = 0.0;         ///< [rad] total signed turn
  int steps = 0;
  bool reached = false;
};

double distanceToPolyline(const PlanarPose& p, const std::vector<PlanarPose>& path) {
  double best = 1e9;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a = path[i].position(), b = path[i + 1].position(), q = p.position();
    const double t = std::clamp((q - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-12), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - q).norm());
  }
  return best;
}

DriveResult drive(PurePursuit& follower, PlanarPose pose, double dt = 0.02, int max_steps = 5000) {
  DriveResult run;
  const std::vector<PlanarPose> path = follower.path();
  for (; run.steps < max_steps; ++run.steps) {
    const PurePursuitCommand c = follower.step(pose);
    if (c.reached) {
      EXPECT_EQ(c.linear, 0.0);
      EXPECT_EQ(c.angular, 0.0);
      run.reached = true;
      break;
    }
    pose.x += c.linear * std::cos(pose.yaw) * dt;
    pose.y += c.linear * std::sin(pose.yaw) * dt;
    pose.yaw = wrapAngle(pose.yaw + c.angular * dt);
    run.turned += c.angular * dt;
    if (path.size() > 1 && !follower.turningOnTheSpot())
      run.max_deviation = std::max(run.max_deviation, distanceToPolyline(pose, path));
  }
  run.end = pose;
  return run;
}

std::vector<PlanarPose> densify(const std::vector<Eigen::Vector2d>& corners, double step = 0.2) {
  std::vector<PlanarPose> path;
  for (size_t i = 0; i + 1 < corners.size(); ++i) {
    const Eigen::Vector2d d = corners[i + 1] - corners[i];
    const int n = static_cast<int>(std::ceil(d.norm() / step));
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d p = corners[i] + d * (static_cast<double>(k) / n);
      path.push_back({p.x(), p.y(), std::atan2(d.y(), d.x())});
    }
  }
  path.push_back({corners.back().x(), corners.back().y(), 0.0});
  return path;
}

TEST(PlanarPose, OfA3dPoseIsItsPositionAndForwardHeading) {
  // Pitched and rolled: the heading is that of the body's x axis seen from above.
  const Eigen::Isometry3d pose = Eigen::Translation3d(1.0, -2.0, 0.3) *
                                 Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX());
  const PlanarPose p = planarPoseOf(pose);
  EXPECT_DOUBLE_EQ(p.x, 1.0);
  EXPECT_DOUBLE_EQ(p.y, -2.0);
  EXPECT_NEAR(p.yaw, 2.5, 1e-12);
  EXPECT_NEAR(planarPoseOf(Eigen::Isometry3d(Eigen::AngleAxisd(-3.0, Eigen::Vector3d::UnitZ()))).yaw, -3.0, 1e-12);
}

TEST(PurePursuit, FollowsAnLShapedPathToItsEnd) {
  PurePursuitOptions options;
  PurePursuit follower(options);
  follower.setPath(densify({{0, 0}, {4, 0}, {4, 3}}));
  const DriveResult run = drive(follower, {0, 0, 0});
  ASSERT_TRUE(run.reached);
  EXPECT_LE(std::hypot(run.end.x - 4, run.end.y - 3), options.goal_tolerance + 1e-9);
  // Corners are cut by about 0.3 lookahead (pure pursuit steers at a point ahead).
  EXPECT_LT(run.max_deviation, 0.35 * options.lookahead);
  // Near the max speed most of the way: about path length / speed, with slack for the ramp.
  EXPECT_LT(run.steps * 0.02, 7.0 / options.max_linear_speed * 1.6);
  EXPECT_EQ(follower.progress(), follower.path().size() - 1);
}

TEST(PurePursuit, TurnsOnTheSpotWhenThePathStartsBehind) {
  PurePursuit follower;
  follower.setPath(densify({{0, 0}, {-3, 0}}));
  PurePursuitCommand c = follower.step({0, 0, 0});
  EXPECT_EQ(c.linear, 0.0);
  EXPECT_GT(std::fabs(c.angular), 0.5);
  const DriveResult run = drive(follower, {0, 0, 0});
  ASSERT_TRUE(run.reached);
  EXPECT_NEAR(run.end.x, -3.0, 0.3);
  EXPECT_LT(run.max_deviation, 0.3);
}

TEST(PurePursuit, ALookAroundTurnsOneFullCircle) {
  PurePursuit follower;
  const double yaw0 = 0.3;
  std::vector<PlanarPose> turn;
  for (int k = 1; k <= 3; ++k) turn.push_back({1.0, 2.0, wrapAngle(yaw0 + 2 * M_PI * k / 3)});
  follower.setPath(turn);
  EXPECT_TRUE(follower.turningOnTheSpot());
  const DriveResult run = drive(follower, {1.0, 2.0, yaw0});
  ASSERT_TRUE(run.reached);
  EXPECT_NEAR(run.turned, 2 * M_PI, 0.25);
  EXPECT_NEAR(run.end.x, 1.0, 1e-12);
  EXPECT_NEAR(run.end.y, 2.0, 1e-12);
}

TEST(PurePursuit, AnEmptyPathOrOneAlreadyReachedStops) {
  PurePursuit follower;
  EXPECT_TRUE(follower.step({0, 0, 0}).reached);
  follower.setPath(densify({{0, 0}, {0.1, 0}}));
  EXPECT_TRUE(follower.step({0, 0, 0}).reached);
}

TEST(PurePursuit, RejectsBadOptions) {
  PurePursuitOptions options;
  options.lookahead = 0.0;
  EXPECT_THROW(PurePursuit{options}, std::invalid_argument);
  options = PurePursuitOptions();
  options.min_linear_speed = 2 * options.max_linear_speed;
  EXPECT_THROW(PurePursuit{options}, std::invalid_argument);
  options = PurePursuitOptions();
  options.max_angular_speed = std::nan("");
  EXPECT_THROW(PurePursuit{options}, std::invalid_argument);
}

}  // namespace
}  // namespace roam
