// The weights (5.13)-(5.14), the objective (5.12) with its closed-form gradient
// (5.15), and Alg. 4, on small random maps.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "ssmi_planner/viewpoint_optimizer.h"
#include "viewpoint_test_maps.h"

namespace roam {
namespace {

using se3::Vector6d;
using test_maps::TestMap;

Eigen::Isometry3d planarPose(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, 0.0);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

/// A pose over a random free cell; `tilted`: off the plane by up to 0.25 m and 0.25 rad.
Eigen::Isometry3d randomPose(const ViewpointGrid& grid, std::mt19937& rng, bool tilted) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int x, y;
  do {
    x = static_cast<int>((0.5 + 0.5 * u(rng)) * (grid.width() - 1));
    y = static_cast<int>((0.5 + 0.5 * u(rng)) * (grid.height() - 1));
  } while (!grid.valid(x, y));
  Eigen::Isometry3d X = planarPose(grid.position(x, y).x() + 0.1 * u(rng), grid.position(x, y).y() + 0.1 * u(rng),
                                   M_PI * u(rng));
  if (tilted) {
    X.translation().z() = 0.25 * u(rng);
    X.rotate(Eigen::AngleAxisd(0.25 * u(rng), Eigen::Vector3d::UnitX()));
    X.rotate(Eigen::AngleAxisd(0.25 * u(rng), Eigen::Vector3d::UnitY()));
  }
  return X;
}

Eigen::Isometry3d perturbed(const Eigen::Isometry3d& X, int axis, double h) {
  return X * se3::expSE3(Vector6d::Unit(axis) * h);
}

struct Step {
  TestMap map;
  std::unique_ptr<FreeDistance> distance;
  std::unique_ptr<ViewpointGrid> grid;
  explicit Step(uint32_t seed) {
    std::mt19937 rng(seed);
    test_maps::randomMap(map, rng);
    distance = std::make_unique<FreeDistance>(FreeDistance::planar(map.grid));
    grid = std::make_unique<ViewpointGrid>(map.grid, *distance, 8);
  }
};

TEST(ViewpointWeights, ConvexCombinationOfTheViewpointsWithinXiMax) {
  Step step(11);
  ViewpointWeights weights{ViewpointWeightOptions()};
  std::mt19937 rng(12);
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::Isometry3d X = randomPose(*step.grid, rng, trial % 2);
    const std::vector<WeightedViewpoint> alpha = weights.weights(X, *step.grid);
    ASSERT_GT(alpha.size(), 100u);
    double sum = 0.0;
    for (const WeightedViewpoint& a : alpha) {
      EXPECT_GE(a.alpha, 0.0);
      sum += a.alpha;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    // Against (5.14) by the generic SE(3) log: every viewpoint with delta <= pi is in
    // the neighbourhood with w = 1 + cos delta, every other one is not.
    const std::vector<NeighbourViewpoint> n = weights.neighbourhood(X, *step.grid, false);
    std::vector<char> inside(static_cast<size_t>(step.grid->width()) * step.grid->height() * 8, 0);
    for (const NeighbourViewpoint& v : n) {
      const double delta = weights.distance(X, step.grid->pose(v.x, v.y, v.r));
      EXPECT_LE(delta, M_PI + 1e-9);
      EXPECT_NEAR(v.weight, 1.0 + std::cos(delta), 1e-9);
      inside[(static_cast<size_t>(v.y) * step.grid->width() + v.x) * 8 + v.r] = 1;
    }
    for (int y = 0; y < step.grid->height(); ++y)
      for (int x = 0; x < step.grid->width(); ++x)
        for (int r = 0; r < 8; ++r) {
          if (!step.grid->valid(x, y) || inside[(static_cast<size_t>(y) * step.grid->width() + x) * 8 + r]) continue;
          EXPECT_GT(weights.distance(X, step.grid->pose(x, y, r)), M_PI - 1e-9) << x << " " << y << " " << r;
        }
  }
}

TEST(ViewpointWeights, GradientsMatchFiniteDifferences) {
  Step step(13);
  ViewpointWeights weights{ViewpointWeightOptions()};
  std::mt19937 rng(14);
  const double h = 1e-6;
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::Isometry3d X = randomPose(*step.grid, rng, trial % 2);
    const std::vector<NeighbourViewpoint> n = weights.neighbourhood(X, *step.grid, true);
    for (size_t k = 0; k < n.size(); k += 37) {
      const Eigen::Isometry3d V = step.grid->pose(n[k].x, n[k].y, n[k].r);
      Vector6d numeric;
      for (int i = 0; i < 6; ++i)
        numeric(i) = (std::cos(weights.distance(perturbed(X, i, h), V)) -
                      std::cos(weights.distance(perturbed(X, i, -h), V))) /
                     (2 * h);
      EXPECT_LT((n[k].gradient - numeric).norm(), 1e-6 * std::max(numeric.norm(), 1e-3)) << trial << " " << k;
    }
    // The normalised weights too, the neighbourhood recomputed at every perturbed pose.
    const std::vector<WeightedViewpoint> alpha = weights.weights(X, *step.grid);
    for (size_t k = 0; k < alpha.size(); k += 53) {
      auto alphaAt = [&](const Eigen::Isometry3d& Y) {
        for (const WeightedViewpoint& a : weights.weights(Y, *step.grid))
          if (a.x == alpha[k].x && a.y == alpha[k].y && a.r == alpha[k].r) return a.alpha;
        return 0.0;
      };
      Vector6d numeric;
      for (int i = 0; i < 6; ++i) numeric(i) = (alphaAt(perturbed(X, i, h)) - alphaAt(perturbed(X, i, -h))) / (2 * h);
      EXPECT_LT((alpha[k].gradient - numeric).norm(), 1e-5 * std::max(numeric.norm(), 1e-6)) << trial << " " << k;
    }
  }
}

TEST(ViewpointWeights, StrideKeepsTheCellsOnTheCoarserGrid) {
  Step step(15);
  ViewpointWeights every{ViewpointWeightOptions()};
  ViewpointWeightOptions coarse_options;
  coarse_options.stride = 2;
  ViewpointWeights coarse{coarse_options};
  std::mt19937 rng(16);
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::Isometry3d X = randomPose(*step.grid, rng, trial % 2);
    // Exactly the full neighbourhood's viewpoints on even world cells, with their weights.
    std::map<std::tuple<int, int, int>, double> expected;
    for (const NeighbourViewpoint& v : every.neighbourhood(X, *step.grid, false))
      if (step.grid->worldX(v.x) % 2 == 0 && step.grid->worldY(v.y) % 2 == 0) expected[{v.x, v.y, v.r}] = v.weight;
    std::map<std::tuple<int, int, int>, double> got;
    for (const NeighbourViewpoint& v : coarse.neighbourhood(X, *step.grid, false)) got[{v.x, v.y, v.r}] = v.weight;
    ASSERT_GT(expected.size(), 20u);
    EXPECT_EQ(got, expected) << trial;
    double sum = 0.0;
    for (const WeightedViewpoint& a : coarse.weights(X, *step.grid)) sum += a.alpha;
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  coarse_options.stride = 0;
  EXPECT_THROW(ViewpointWeights{coarse_options}, std::invalid_argument);
}

TEST(ViewpointWeights, DifferentiableWhereAViewpointLeavesTheNeighbourhood) {
  Step step(15);
  ViewpointWeights weights{ViewpointWeightOptions()};
  std::mt19937 rng(16);
  // A pose with a viewpoint ahead along +x of its frame, just beyond xi_max, and the
  // path X0 exp(s e_x) that brings it inside at s*.
  Eigen::Isometry3d X0;
  int vx = -1, vy = -1, vr = -1;
  for (int trial = 0; trial < 20 && vx < 0; ++trial) {
    X0 = randomPose(*step.grid, rng, false);
    for (int y = 0; y < step.grid->height() && vx < 0; ++y)
      for (int x = 0; x < step.grid->width() && vx < 0; ++x)
        for (int r = 0; r < 8; ++r) {
          if (!step.grid->valid(x, y)) continue;
          const double delta = weights.distance(X0, step.grid->pose(x, y, r));
          const Eigen::Vector3d t = X0.inverse() * step.grid->position(x, y);
          if (delta > M_PI && delta < M_PI + 0.5 && t.x() > 0.5 && std::fabs(t.y()) < 0.5) {
            vx = x, vy = y, vr = r;
            break;
          }
        }
  }
  ASSERT_GE(vx, 0);
  const Eigen::Isometry3d V = step.grid->pose(vx, vy, vr);
  auto at = [&](double s) { return perturbed(X0, 0, s); };
  double lo = 0.0, hi = 2.0;  // delta(lo) > pi >= delta(hi)
  ASSERT_LE(weights.distance(at(hi), V), M_PI);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (weights.distance(at(mid), V) > M_PI ? lo : hi) = mid;
  }
  auto alphaOf = [&](double s, double* slope) {
    *slope = 0.0;
    for (const WeightedViewpoint& a : weights.weights(at(s), *step.grid))
      if (a.x == vx && a.y == vy && a.r == vr) {
        *slope = a.gradient(0);
        return a.alpha;
      }
    return 0.0;
  };
  double typical = 0.0, largest = 0.0;
  for (const WeightedViewpoint& a : weights.weights(at(hi), *step.grid)) {
    typical = std::max(typical, std::fabs(a.gradient(0)));
    largest = std::max(largest, a.alpha);
  }
  double slope;
  for (double h : {1e-2, 1e-3, 1e-4}) {
    EXPECT_EQ(alphaOf(lo - h, &slope), 0.0);  // outside: zero, and so is its slope
    const double inside = alphaOf(hi + h, &slope);
    EXPECT_GT(inside, 0.0);
    EXPECT_LT(inside, 10.0 * h * h * largest);          // alpha ~ (s - s*)^2 ...
    EXPECT_LT(std::fabs(slope), 10.0 * h * typical);  // ... its slope ~ (s - s*): continuous at s*
  }
}

ViewpointOptimizerOptions optimizerOptions(ViewpointMode mode) {
  ViewpointOptimizerOptions o;
  o.information.mode = mode;
  o.information.band.traversable_classes = {test_maps::kFloor};
  o.information.planar_range = 6.0;
  o.information.pattern = SensorPattern::lidar(10, M_PI / 2, 2, -0.2, 0.2, 5.0);
  return o;
}

/// Central differences of f (5.12) per pose and axis against the closed form.
double gradientError(ViewpointOptimizer& optimizer, const std::vector<Eigen::Isometry3d>& poses) {
  const TrajectoryEvaluation e = optimizer.evaluate(poses);
  const double h = 1e-5;
  double error = 0.0, norm = 0.0;
  for (size_t t = 0; t < poses.size(); ++t)
    for (int i = 0; i < 6; ++i) {
      std::vector<Eigen::Isometry3d> plus = poses, minus = poses;
      plus[t] = perturbed(poses[t], i, h);
      minus[t] = perturbed(poses[t], i, -h);
      const double numeric = (optimizer.evaluate(plus, false).value - optimizer.evaluate(minus, false).value) / (2 * h);
      error += std::pow(e.poses[t].gradient(i) - numeric, 2);
      norm += numeric * numeric;
    }
  return std::sqrt(error / norm);
}

TEST(ViewpointObjective, ClosedFormGradientMatchesFiniteDifferences) {
  for (ViewpointMode mode : {ViewpointMode::kExp2d, ViewpointMode::kExp3d})
    for (uint32_t seed : {21u, 22u, 23u}) {
      TestMap map;
      std::mt19937 rng(seed);
      test_maps::randomMap(map, rng);
      ViewpointOptimizerOptions o = optimizerOptions(mode);
      // A collision term that matters, and poses close enough for the overlap term.
      o.objective.collision_weight = seed == 22u ? 0.5 : 5e-4;
      // The coarser viewpoint grid of team planning is the same function on fewer cells.
      if (seed == 23u) o.objective.weights.stride = 2;
      ViewpointOptimizer optimizer(o);
      optimizer.prepare(map.tree, map.grid);
      std::vector<Eigen::Isometry3d> poses;
      for (int t = 0; t < 4; ++t) poses.push_back(randomPose(optimizer.viewpoints(), rng, t % 2));
      const TrajectoryEvaluation e = optimizer.evaluate(poses);
      EXPECT_GT(e.information, 0.0);
      for (const PoseEvaluation& p : e.poses) EXPECT_GT(p.viewpoints, 50);
      EXPECT_LT(gradientError(optimizer, poses), 1e-3) << static_cast<int>(mode) << " seed " << seed;
      EXPECT_NEAR(e.value, e.information + e.collision - e.overlap, 1e-9 * std::fabs(e.value));
    }
}

TEST(ViewpointObjective, GradientAtPosesFacingAwayFromViewpointsByExactlyPi) {
  // Grid-aligned paths give headings of multiples of 45 degrees: the viewpoints of the
  // opposite heading lie on log's cut locus (|theta| = pi), where delta has a kink.
  TestMap map;
  std::mt19937 rng(24);
  test_maps::randomMap(map, rng);
  ViewpointOptimizer optimizer(optimizerOptions(ViewpointMode::kExp2d));
  optimizer.prepare(map.tree, map.grid);
  std::vector<Eigen::Isometry3d> poses;
  for (int t = 0; t < 4; ++t) {
    const Eigen::Isometry3d X = randomPose(optimizer.viewpoints(), rng, false);
    poses.push_back(planarPose(X.translation().x(), X.translation().y(), t * M_PI / 4));
  }
  // The mean of both branches is what central differences measure, to O(h^2); either
  // branch alone is off by ~5e-4 on this map.
  EXPECT_LT(gradientError(optimizer, poses), 1e-6);
}

TEST(ViewpointObjective, OverlapPenaltyOfPosesCloserThanTwiceDeltaQ) {
  TestMap map;
  map.explore(-6.0, -4.0, 6.0, 4.0, 3);
  map.project();
  ViewpointOptimizerOptions o = optimizerOptions(ViewpointMode::kExp2d);
  o.objective.fov_diameter = 1.0;  // delta_q = 3 m
  ViewpointOptimizer optimizer(o);
  optimizer.prepare(map.tree, map.grid);
  const std::vector<Eigen::Isometry3d> poses = {planarPose(-2.0, 0.0, 0.0), planarPose(2.0, 0.0, M_PI / 2),
                                                planarPose(4.5, 0.0, 0.0)};
  const TrajectoryEvaluation e = optimizer.evaluate(poses);
  // Pairs 4 m (gap 2 m) and 2.5 m (gap 3.5 m) apart; 6.5 m is beyond 2 delta_q.
  EXPECT_NEAR(e.overlap, 2.0 * 2.0 + 3.5 * 3.5, 1e-9);
  o.objective.fov_diameter = -1.0;
  EXPECT_THROW(ViewpointOptimizer{o}, std::invalid_argument);
}

TEST(ResamplePath, EqualStepsToTheEndHeadingAlong) {
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {3, 0}, {3, 0}, {3, 2}};  // 5 m, a repeated point
  const auto poses = resamplePath(path, 5);
  ASSERT_EQ(poses.size(), 5u);
  const double expected[5][3] = {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {3, 1, M_PI / 2}, {3, 2, M_PI / 2}};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(poses[i].translation().x(), expected[i][0], 1e-12) << i;
    EXPECT_NEAR(poses[i].translation().y(), expected[i][1], 1e-12) << i;
    EXPECT_EQ(poses[i].translation().z(), 0.0);
    const Eigen::Vector3d heading = poses[i].linear().col(0);
    EXPECT_NEAR(std::atan2(heading.y(), heading.x()), expected[i][2], 1e-12) << i;
  }
  EXPECT_EQ(resamplePath({{1, 2}}, 3).size(), 3u);
  EXPECT_TRUE(resamplePath({}, 3).empty());
  EXPECT_THROW(resamplePath(path, 0), std::invalid_argument);
}

/// Explored ground 14 m x 8 m (frontiers beyond) with a wall 0.6 m to the left of a
/// straight frontier path along y = 0.
struct WallBesideThePath {
  TestMap map;
  std::vector<Eigen::Isometry3d> initial;
  WallBesideThePath() {
    map.explore(-6.0, -4.0, 8.0, 4.0, 5);
    map.observe(Eigen::AlignedBox3d(Eigen::Vector3d(-4.0, 0.6, 0.0), Eigen::Vector3d(4.0, 1.0, 1.6)),
                test_maps::kWall, 5);
    map.project();
    std::vector<Eigen::Vector2d> path;
    for (int i = 0; i <= 50; ++i) path.emplace_back(-5.0 + 0.2 * i, 0.1);
    initial = resamplePath(path, 5);
  }
};

double meanClearance(const FreeDistance& obstacles, const ViewpointGrid& grid,
                     const std::vector<Eigen::Isometry3d>& poses) {
  double sum = 0.0;
  for (const Eigen::Isometry3d& X : poses) {
    int x, y;
    grid.cellOf(X.translation().x(), X.translation().y(), x, y);
    sum += obstacles.at(x, y);
  }
  return sum / poses.size();
}

TEST(ViewpointOptimizer, MovesAwayFromAnObstacleBesideThePath) {
  for (ViewpointMode mode : {ViewpointMode::kExp2d, ViewpointMode::kExp3d}) {
    WallBesideThePath s;
    ViewpointOptimizer optimizer(optimizerOptions(mode));
    const ViewpointOptimization result = optimizer.optimize(s.map.tree, s.map.grid, s.initial);
    const FreeDistance obstacles = FreeDistance::planar(s.map.grid, DistanceTo::kOccupied);
    const double before = meanClearance(obstacles, optimizer.viewpoints(), s.initial);
    const double after = meanClearance(obstacles, optimizer.viewpoints(), result.poses);
    const TrajectoryEvaluation initial = optimizer.evaluate(s.initial, false);
    EXPECT_GT(result.iterations, 0);
    EXPECT_GT(after, before + 0.2) << static_cast<int>(mode);
    EXPECT_GE(result.evaluation.information, initial.information) << static_cast<int>(mode);
    for (const Eigen::Isometry3d& X : result.poses) {
      // Still a ground pose, on free cells.
      EXPECT_NEAR(X.translation().z(), 0.0, 1e-9);
      EXPECT_NEAR(X.linear()(2, 2), 1.0, 1e-9);
      int x, y;
      ASSERT_TRUE(optimizer.viewpoints().cellOf(X.translation().x(), X.translation().y(), x, y));
      EXPECT_TRUE(optimizer.viewpoints().valid(x, y));
    }
  }
}

TEST(ViewpointOptimizer, Alg4ClimbsAndStops) {
  WallBesideThePath s;
  ViewpointOptimizerOptions o = optimizerOptions(ViewpointMode::kExp2d);
  ViewpointOptimizer optimizer(o);
  EXPECT_THROW(optimizer.optimize(s.initial), std::logic_error);  // no planning step yet
  const ViewpointOptimization result = optimizer.optimize(s.map.tree, s.map.grid, s.initial);
  ASSERT_EQ(result.objective.size(), static_cast<size_t>(result.iterations) + 1);
  EXPECT_LE(result.iterations, o.max_iterations);
  for (size_t k = 1; k < result.objective.size(); ++k) EXPECT_GT(result.objective[k], result.objective[k - 1]);
  EXPECT_EQ(result.objective.back(), result.evaluation.value);
  // Stopped by n_max, by an improvement below 0.1%, or for want of an improving step
  // (then a second run from its poses finds none either).
  if (result.iterations < o.max_iterations && result.iterations > 0) {
    const double last = result.objective.back() - result.objective[result.objective.size() - 2];
    const ViewpointOptimization again = optimizer.optimize(result.poses);
    EXPECT_TRUE(last < 1e-3 * std::fabs(result.objective[result.objective.size() - 2]) || again.iterations == 0);
  }
  o.max_iterations = 3;
  ViewpointOptimizer three(o);
  EXPECT_LE(three.optimize(s.map.tree, s.map.grid, s.initial).iterations, 3);
  o.max_iterations = 0;
  ViewpointOptimizer none(o);
  const ViewpointOptimization unchanged = none.optimize(s.map.tree, s.map.grid, s.initial);
  EXPECT_EQ(unchanged.iterations, 0);
  EXPECT_TRUE(unchanged.poses[2].isApprox(s.initial[2]));
  // The information of the first step is cached: the second one computes nothing new.
  const size_t computed = optimizer.information().computedViewpoints();
  optimizer.optimize(s.map.tree, s.map.grid, s.initial);
  EXPECT_EQ(optimizer.information().computedViewpoints(), computed);
  optimizer.invalidateAll();
  EXPECT_THROW(optimizer.evaluate(s.initial), std::logic_error);
}

}  // namespace
}  // namespace roam
