// Pure pursuit in closed loop with an ideal unicycle: paths are followed closely, the
// goal is reached and the robot stops; look-arounds turn a full circle; kept clear of an
// obstacle at a corner, the robot does not turn back and forth, drives no command that
// would bring it closer than its padded footprint, and gets round where the path
// itself keeps that clearance.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ssmi_planner/motion_check.h"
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

/// [m] the base of the corner scenes, and how much farther commands keep it off obstacles
/// (roam/PathFollower's ~footprint_radius and ~footprint_padding in the simulated team).
constexpr double kCornerFootprint = 0.3, kCornerPadding = 0.05;

/// A corner scene: a path east to (1, 0), then turning by `turn` for 2 m; a 0.4 m block
/// on the inside of the turn near the corner; 0.2 m cells.
struct CornerScene {
  std::vector<PlanarPose> path;
  OccupancyGrid2D grid;
  PlanarPose start;
};

/// [m] the least distance from the scene's path (its poses and the segments between)
/// to the block.
double pathClearance(const CornerScene& scene) {
  double least = 1e9;
  for (size_t i = 0; i + 1 < scene.path.size(); ++i)
    for (int k = 0; k < 10; ++k) {
      const Eigen::Vector2d a = scene.path[i].position(), b = scene.path[i + 1].position();
      const Eigen::Vector2d p = a + (b - a) * (k / 10.0);
      least = std::min(least, distanceToOccupied(scene.grid, p.x(), p.y(), 1.0));
    }
  return least;
}

CornerScene cornerScene(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  CornerScene scene;
  const double turn = (u(rng) < 0.5 ? -1.0 : 1.0) * (0.8 + 1.4 * u(rng));
  const Eigen::Vector2d corner(1.0, 0.0);
  scene.path = densify({{-1, 0}, corner, corner + 2.0 * Eigen::Vector2d(std::cos(turn), std::sin(turn))});
  OccupancyGrid2D& g = scene.grid;
  g.resolution = 0.2;
  g.origin_x = g.origin_y = -3.0;
  g.width = g.height = 40;
  g.cells.assign(1600, OccupancyGrid2D::kFree);
  const double bx = corner.x() - 0.6 + 0.8 * u(rng), by = std::copysign(0.35 + 0.3 * u(rng), turn);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      if (std::fabs(g.origin_x + (x + 0.5) * g.resolution - bx) < 0.25 &&
          std::fabs(g.origin_y + (y + 0.5) * g.resolution - by) < 0.25)
        g.cells[static_cast<size_t>(y) * g.width + x] = OccupancyGrid2D::kOccupied;
  scene.start = {-1.0 + 0.3 * u(rng), 0.2 * (u(rng) - 0.5), 0.5 * (u(rng) - 0.5)};
  return scene;
}

/// A corner scene whose path keeps the padded base off the block (as the planner's
/// paths keep robot_radius off mapped obstacles): a base that follows it need not touch.
CornerScene clearCornerScene(std::mt19937& rng) {
  for (;;) {
    CornerScene scene = cornerScene(rng);
    if (pathClearance(scene) >= kCornerFootprint + kCornerPadding) return scene;
  }
}

/// How a corner scene was driven.
struct CornerRun {
  bool got_round = false;  ///< reached the end without standing within 0.2 m for 5 s
  int unclear_commands = 0;  ///< driven (linear speed not 0) although motionIsClear refused them
  int turn_reversals = 0;    ///< how often the turn rate changed sign (beyond 0.1 rad/s either way)
};

/// Drives the scene as roam/PathFollower does (commands checked with motionIsClear for the
/// padded base over 0.6 s, a cell's lookahead where they are not clear).
CornerRun driveCorner(const CornerScene& scene, int close_tracking_poses) {
  PurePursuitOptions options;
  options.close_tracking_poses = close_tracking_poses;
  PurePursuit follower(options);
  follower.setPath(scene.path);
  PlanarPose pose = scene.start;
  Eigen::Vector2d watched = pose.position();
  double watched_since = 0.0;
  const double dt = 0.05;
  CornerRun run;
  double last_turn = 0.0;
  for (int k = 0; k < 1200; ++k) {
    const auto clear = [&](const PurePursuitCommand& c) {
      return motionIsClear(scene.grid, kCornerFootprint, kCornerPadding, pose, c.linear, c.angular, 0.6);
    };
    const PurePursuitCommand c = follower.stepKeepingClear(pose, clear, scene.grid.resolution);
    if (c.reached) {
      run.got_round = true;
      return run;
    }
    run.unclear_commands += c.linear != 0.0 && !clear(c);
    if (std::fabs(c.angular) > 0.1) {
      run.turn_reversals += last_turn * c.angular < 0.0;
      last_turn = c.angular;
    }
    pose.x += c.linear * std::cos(pose.yaw) * dt;
    pose.y += c.linear * std::sin(pose.yaw) * dt;
    pose.yaw = wrapAngle(pose.yaw + c.angular * dt);
    if ((pose.position() - watched).norm() > 0.2) {
      watched = pose.position();
      watched_since = k * dt;
    }
    if (k * dt - watched_since > 5.0) return run;
  }
  return run;
}

bool getsRound(const CornerScene& scene, int close_tracking_poses) {
  return driveCorner(scene, close_tracking_poses).got_round;
}

TEST(PurePursuit, AtACornerObstacleItDoesNotTurnBackAndForth) {
  // Switching back to the lookahead as soon as its command is clear again (0 poses of
  // close tracking, as the follower did) turned the robot back and forth on the spot at
  // many of these corners (in team runs for up to 30 s); tracking closely for a few
  // poses does not.
  std::mt19937 rng(1);
  int switching_back = 0, latched = 0;
  const int scenes = 200;
  for (int i = 0; i < scenes; ++i) {
    const CornerScene scene = cornerScene(rng);
    switching_back += driveCorner(scene, 0).turn_reversals >= 4;
    latched += driveCorner(scene, PurePursuitOptions().close_tracking_poses).turn_reversals >= 4;
  }
  EXPECT_GT(switching_back, scenes / 10) << "the scenes must hold the corners where that happens";
  EXPECT_EQ(latched, 0) << "of " << scenes << " corner scenes";
}

TEST(PurePursuit, KeptClearOfACornerObstacleItGetsRoundWhereThePathIsClear) {
  std::mt19937 rng(2);
  int stuck = 0;
  const int scenes = 200;
  for (int i = 0; i < scenes; ++i) stuck += !getsRound(clearCornerScene(rng), PurePursuitOptions().close_tracking_poses);
  EXPECT_EQ(stuck, 0) << "of " << scenes << " corner scenes whose path keeps the padded base off the block";
}

TEST(PurePursuit, KeptClearOfACornerObstacleEveryCommandItDrivesIsClear) {
  // The close command was driven whether it was clear or not: in explore runs the base
  // followed such commands into door leaves. Only turns on the spot may be left (they
  // are always clear for a round base). Where the path itself comes closer to the block
  // than the padded base may, the base stands before it (the follower's watchdog then
  // reports the path blocked); where it does not, the base gets round.
  std::mt19937 rng(3);
  int unclear = 0, stood = 0;
  const int scenes = 200;
  for (int i = 0; i < scenes; ++i) {
    const CornerRun run = driveCorner(cornerScene(rng), PurePursuitOptions().close_tracking_poses);
    unclear += run.unclear_commands;
    stood += !run.got_round;
  }
  EXPECT_EQ(unclear, 0) << "commands driven that motionIsClear refused, in " << scenes << " corner scenes";
  EXPECT_GT(stood, scenes / 2) << "most of these paths pass the block closer than the padded base may";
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
  options = PurePursuitOptions();
  options.close_tracking_poses = -1;
  EXPECT_THROW(PurePursuit{options}, std::invalid_argument);
}

}  // namespace
}  // namespace roam
