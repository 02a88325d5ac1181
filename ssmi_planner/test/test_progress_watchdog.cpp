// ProgressWatchdog: a robot that stays within the distance for the timeout while
// watched is stuck; moving that far, or not being watched, starts the watch again.
#include "ssmi_planner/progress_watchdog.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace roam {
namespace {

TEST(ProgressWatchdog, StuckAfterTheTimeoutWithinTheDistance) {
  ProgressWatchdog watch(0.2, 5.0);
  EXPECT_FALSE(watch.stuck({0.0, 0.0}, 0.0, true));
  // Turning back and forth on the spot with a little jitter: no progress.
  EXPECT_FALSE(watch.stuck({0.05, 0.0}, 2.0, true));
  EXPECT_FALSE(watch.stuck({-0.1, 0.1}, 4.9, true));
  EXPECT_TRUE(watch.stuck({0.1, -0.1}, 5.0, true));
  EXPECT_TRUE(watch.stuck({0.1, -0.1}, 6.0, true)) << "stays stuck while nothing changes";
  EXPECT_EQ(watch.distance(), 0.2);
  EXPECT_EQ(watch.timeout(), 5.0);
}

TEST(ProgressWatchdog, MovingTheDistanceStartsTheWatchAgain) {
  ProgressWatchdog watch(0.2, 5.0);
  EXPECT_FALSE(watch.stuck({0.0, 0.0}, 0.0, true));
  EXPECT_FALSE(watch.stuck({0.25, 0.0}, 4.0, true)) << "got away: the watch begins at (0.25, 0)";
  EXPECT_FALSE(watch.stuck({0.3, 0.0}, 8.9, true));
  EXPECT_TRUE(watch.stuck({0.3, 0.0}, 9.0, true));
  // A robot driving steadily is never stuck.
  ProgressWatchdog driving(0.2, 5.0);
  for (int i = 0; i <= 200; ++i) EXPECT_FALSE(driving.stuck({0.05 * i, 0.0}, 0.5 * i, true)) << i;
}

TEST(ProgressWatchdog, NotWatchedOrResetStartsAgain) {
  ProgressWatchdog watch(0.05, 2.0);
  EXPECT_FALSE(watch.stuck({1.0, 1.0}, 0.0, true));
  EXPECT_FALSE(watch.stuck({1.0, 1.0}, 1.9, false)) << "e.g. the command turns on the spot";
  EXPECT_FALSE(watch.stuck({1.0, 1.0}, 3.0, true)) << "the watch begins again at 3 s";
  EXPECT_FALSE(watch.stuck({1.0, 1.0}, 4.9, true));
  EXPECT_TRUE(watch.stuck({1.0, 1.0}, 5.0, true));
  watch.reset();
  EXPECT_FALSE(watch.stuck({1.0, 1.0}, 6.0, true));
  EXPECT_TRUE(watch.stuck({1.0, 1.0}, 8.0, true));
}

TEST(ProgressWatchdog, RejectsBadOptions) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ProgressWatchdog(0.0, 5.0), std::invalid_argument);
  EXPECT_THROW(ProgressWatchdog(0.2, -1.0), std::invalid_argument);
  EXPECT_THROW(ProgressWatchdog(nan, 5.0), std::invalid_argument);
  EXPECT_THROW(ProgressWatchdog(0.2, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

}  // namespace
}  // namespace roam
