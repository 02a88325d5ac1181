// Drive scripts: parsing, the command at a time, and the built-in paths integrated exactly.
#include "roam_sim/drive_script.h"

#include "roam_sim/diff_drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace roam {
namespace sim {
namespace {

/// The pose after following `script` once at exactly its commands (no acceleration limit).
Pose2D follow(const DriveScript& script) {
  Pose2D pose;
  for (const DriveSegment& s : script.segments()) pose = DiffDrive::integrate(pose, s.linear, s.angular, s.seconds);
  return pose;
}

/// The script's total rotation [rad] (the pose's yaw is wrapped).
double totalTurn(const DriveScript& script) {
  double turn = 0.0;
  for (const DriveSegment& s : script.segments()) turn += s.angular * s.seconds;
  return turn;
}

TEST(DriveScript, ParsesSegmentsCommentsAndBlankLines) {
  const DriveScript s = DriveScript::parse(
      "# forward, then turn\n"
      "0.5 0 2   # straight\n"
      "\n"
      "  0 -1.5 0.5\n");
  ASSERT_EQ(s.segments().size(), 2u);
  EXPECT_DOUBLE_EQ(s.segments()[0].linear, 0.5);
  EXPECT_DOUBLE_EQ(s.segments()[0].angular, 0.0);
  EXPECT_DOUBLE_EQ(s.segments()[0].seconds, 2.0);
  EXPECT_DOUBLE_EQ(s.segments()[1].angular, -1.5);
  EXPECT_DOUBLE_EQ(s.duration(), 2.5);
}

TEST(DriveScript, CommandAtATimeRepeatsTheScript) {
  const DriveScript s = DriveScript::parse("0.5 0 2\n0 -1.5 0.5\n");
  EXPECT_DOUBLE_EQ(s.at(0.0).linear, 0.5);
  EXPECT_DOUBLE_EQ(s.at(1.999).linear, 0.5);
  EXPECT_DOUBLE_EQ(s.at(2.0).linear, 0.0);
  EXPECT_DOUBLE_EQ(s.at(2.0).angular, -1.5);
  EXPECT_DOUBLE_EQ(s.at(2.499).angular, -1.5);
  EXPECT_DOUBLE_EQ(s.at(2.5).linear, 0.5) << "from duration() on the script starts again";
  EXPECT_DOUBLE_EQ(s.at(4.6).angular, -1.5);
  EXPECT_DOUBLE_EQ(s.at(-0.1).linear, 0.0);
  EXPECT_DOUBLE_EQ(s.at(-0.1).angular, 0.0);
}

TEST(DriveScript, MalformedScriptsThrowNamingTheLine) {
  for (const char* text : {"1 2\n", "1 2 3 4\n", "a b c\n", "1 0 0\n", "1 0 -2\n", "nan 0 1\n", "0 inf 1\n"}) {
    SCOPED_TRACE(text);
    try {
      DriveScript::parse(std::string("0 0 1\n") + text);
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(DriveScript::parse("# nothing\n\n"), std::runtime_error);
  EXPECT_THROW(DriveScript::fromFile("/nonexistent/script.txt"), std::runtime_error);
  EXPECT_THROW(DriveScript::builtin("circle"), std::invalid_argument);
}

TEST(DriveScript, SquareReturnsToItsStartAfterFourLeftTurns) {
  const DriveScript square = DriveScript::builtin("square");
  ASSERT_EQ(square.segments().size(), 8u);
  const Pose2D end = follow(square);
  EXPECT_NEAR(end.x, 0.0, 1e-9);
  EXPECT_NEAR(end.y, 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(end.yaw, 2 * M_PI), 0.0, 1e-9);
  EXPECT_NEAR(totalTurn(square), 2 * M_PI, 1e-9);
  // Its corners: (1, 0), (1, 1), (0, 1), all to the left.
  Pose2D p;
  for (int i = 0; i < 4; ++i) p = DiffDrive::integrate(p, square.segments()[i].linear, square.segments()[i].angular,
                                                       square.segments()[i].seconds);
  EXPECT_NEAR(p.x, 1.0, 1e-9);
  EXPECT_NEAR(p.y, 1.0, 1e-9);
  EXPECT_NEAR(square.duration(), 4 * (1.0 / 0.5 + M_PI / 2 / 1.0), 1e-9);
}

TEST(DriveScript, TurnInPlaceTurnsOnceOnTheSpot) {
  const DriveScript turn = DriveScript::builtin("turn_in_place");
  const Pose2D end = follow(turn);
  EXPECT_NEAR(end.x, 0.0, 1e-12);
  EXPECT_NEAR(end.y, 0.0, 1e-12);
  EXPECT_NEAR(std::remainder(end.yaw, 2 * M_PI), 0.0, 1e-9);
  EXPECT_NEAR(totalTurn(turn), 2 * M_PI, 1e-9);
}

TEST(DriveScript, NamedIsABuiltInOrAFile) {
  for (const std::string& name : DriveScript::builtinNames())
    EXPECT_EQ(DriveScript::named(name).segments().size(), DriveScript::builtin(name).segments().size()) << name;
  const std::string path = ::testing::TempDir() + "drive_script_" + std::to_string(::getpid()) + ".txt";
  std::ofstream(path) << "0.3 0.1 4\n";
  const DriveScript file = DriveScript::named(path);
  std::remove(path.c_str());
  ASSERT_EQ(file.segments().size(), 1u);
  EXPECT_DOUBLE_EQ(file.segments()[0].angular, 0.1);
  EXPECT_THROW(DriveScript::named("squares"), std::runtime_error) << "neither a built-in nor a file";
}

}  // namespace
}  // namespace sim
}  // namespace roam
