// Team planning (Alg. 7): the FoV-overlap term (6.16) and its gradient, consensus of
// the robots' team plans, negotiation of overlapping viewpoints, and the adapters to
// the viewpoint objective and frontier paths of ssmi_planner.
#include <gtest/gtest.h>

#include <random>

#include "roam_consensus/fov_overlap.h"
#include "roam_consensus/frontier_team_plan.h"
#include "roam_consensus/team_plan_consensus.h"
#include "roam_consensus/viewpoint_gradient.h"
#include "viewpoint_test_maps.h"

namespace roam {
namespace {

Eigen::Isometry3d planar(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, 0.0);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

TeamPlan randomPlan(int robots, int horizon, double spread, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TeamPlan plan(robots, horizon);
  for (Eigen::Isometry3d& X : plan.poses()) X = planar(spread * u(rng), spread * u(rng), M_PI * u(rng));
  return plan;
}

/// No information or collision term: only the team terms act.
std::vector<se3::Vector6d> noObjective(const std::vector<Eigen::Isometry3d>& poses) {
  return std::vector<se3::Vector6d>(poses.size(), se3::Vector6d::Zero());
}

TEST(FovOverlap, GradientMatchesFiniteDifferencesForEveryPose) {
  std::mt19937 rng(2);
  const TeamPlan plan = randomPlan(3, 3, 4.0, rng);  // d_q = 2.5: some pairs overlap, some do not
  for (int self = 0; self < 3; ++self) {
    std::vector<se3::Vector6d> g;
    const double f = fovOverlap(plan, self, 2.5, 0.3, &g);
    EXPECT_LT(f, 0.0);
    for (size_t k = 0; k < plan.poses().size(); ++k)
      for (int axis = 0; axis < 6; ++axis) {
        TeamPlan up = plan, down = plan;
        const double h = 1e-6;
        up.poses()[k] = up.poses()[k] * se3::expSE3(se3::Vector6d::Unit(axis) * h);
        down.poses()[k] = down.poses()[k] * se3::expSE3(se3::Vector6d::Unit(axis) * -h);
        const double numeric = (fovOverlap(up, self, 2.5, 0.3, nullptr) - fovOverlap(down, self, 2.5, 0.3, nullptr)) / (2 * h);
        EXPECT_NEAR(g[k](axis), numeric, 1e-5) << "self " << self << " pose " << k << " axis " << axis;
      }
  }
}

TEST(FovOverlap, CountsOwnPairsOnceAndOthersOnce) {
  // Robot 0 at x = 0 and 1, robot 1 at x = 3; d_q = 1: q = (2 - distance)^2 where positive.
  TeamPlan plan(2, 2);
  plan.pose(0, 0) = planar(0, 0, 0);
  plan.pose(0, 1) = planar(1, 0, 0);
  plan.pose(1, 0) = planar(2.5, 0, 0);
  plan.pose(1, 1) = planar(9, 0, 0);
  // Own pair 0-1: (2 - 1)^2; with robot 1: (2 - 1.5)^2 from x = 1 only.
  EXPECT_NEAR(fovOverlap(plan, 0, 1.0, 1.0, nullptr), -(1.0 + 0.25), 1e-12);
  EXPECT_NEAR(fovOverlap(plan, 1, 1.0, 1.0, nullptr), -0.25, 1e-12);
}

/// Robots iterating Alg. 7 in lockstep, each sending its plan to its neighbours after
/// every iteration.
struct PlanningTeam {
  CommunicationGraph graph;
  std::vector<TeamPlanConsensus> robots;
  PlanningTeam(const CommunicationGraph& g, const TeamPlanOptions& options, int horizon) : graph(g) {
    for (int i = 0; i < g.size(); ++i) robots.emplace_back(options, g, i, horizon);
  }
  /// phi of (6.17), each edge once.
  double disagreement() const {
    double phi = 0.0;
    for (int i = 0; i < graph.size(); ++i)
      for (int j : graph.neighbours(i))
        if (j > i)
          phi += graph.weight(i, j) *
                 planDistanceSquared(robots[i].plan(), robots[j].plan(), robots[i].options().gamma);
    return phi;
  }
  void iterate(const std::vector<TrajectoryGradient>& objectives) {
    for (int i = 0; i < graph.size(); ++i)
      for (int j : graph.neighbours(i)) EXPECT_TRUE(robots[j].receive(i, robots[i].round(), robots[i].plan()));
    for (int i = 0; i < graph.size(); ++i) robots[i].iterate(objectives[i]);
  }
};

TEST(TeamPlanConsensus, RobotsStartingFromDifferentPlansAgree) {
  // Each robot pulls its own trajectory towards its own goal (f = -|p - goal|^2) and
  // starts from its own plan of the whole team: the plans still come to agree.
  TeamPlanOptions options;
  options.iterations = 600;
  PlanningTeam team(CommunicationGraph::make(Topology::kFull, 3), options, 4);
  std::mt19937 rng(5);
  const TeamPlan common = randomPlan(3, 4, 30.0, rng);
  std::vector<TrajectoryGradient> objectives;
  for (int i = 0; i < 3; ++i) {
    TeamPlan mine = common;  // each robot's view differs by metres and tenths of radians
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Eigen::Isometry3d& X : mine.poses()) X = X * planar(2.0 * u(rng), 2.0 * u(rng), 0.3 * u(rng));
    team.robots[i].start(1, mine);
    const Eigen::Vector3d goal(10.0 * i, -5.0, 0.0);
    objectives.push_back([goal](const std::vector<Eigen::Isometry3d>& poses) {
      std::vector<se3::Vector6d> g(poses.size(), se3::Vector6d::Zero());
      for (size_t k = 0; k < poses.size(); ++k)
        g[k].head<3>() = poses[k].linear().transpose() * (-2.0 * 0.05 * (poses[k].translation() - goal));
      return g;
    });
  }
  const double phi0 = team.disagreement();
  ASSERT_GT(phi0, 10.0);
  double after100 = 0.0;
  for (int k = 0; k < 600; ++k) {
    team.iterate(objectives);
    if (k == 99) after100 = team.disagreement();
  }
  EXPECT_LT(after100, 0.1 * phi0);
  EXPECT_LT(team.disagreement(), 1e-3 * phi0);
  for (const TeamPlanConsensus& r : team.robots) EXPECT_TRUE(r.finished());
}

TEST(TeamPlanConsensus, OverlapPenaltyPushesTwoRobotsViewpointsApart) {
  // Two robots with viewpoints 4.1 m apart (d_q = 20 m: they overlap). With Table 6.1's
  // gamma_q and alpha_p one round of k_p = 20 iterations parts them by about 0.5 m:
  // 2 gamma_q (2 d_q - 4.1) per pose and robot, times sum_k 0.1 / (k + 1) = 0.36.
  const auto gap = [](const TeamPlan& p) { return (p.pose(0, 0).translation() - p.pose(1, 0).translation()).norm(); };
  for (double gamma_q : {1e-2, 0.0}) {
    TeamPlanOptions options;
    options.overlap_weight = gamma_q;
    PlanningTeam team(CommunicationGraph::make(Topology::kFull, 2), options, 1);
    TeamPlan initial(2, 1);
    initial.pose(0, 0) = planar(0.0, 0.0, 0.0);
    initial.pose(1, 0) = planar(4.0, 1.0, 1.0);
    for (TeamPlanConsensus& r : team.robots) r.start(3, initial);
    for (int k = 0; k < options.iterations; ++k) team.iterate({noObjective, noObjective});
    for (const TeamPlanConsensus& r : team.robots) {
      if (gamma_q > 0.0) {
        EXPECT_GT(gap(r.plan()), gap(initial) + 0.4);
        // They part along the line between them.
        const Eigen::Vector3d d = r.plan().pose(1, 0).translation() - r.plan().pose(0, 0).translation();
        EXPECT_GT(d.normalized().dot(Eigen::Vector3d(4.0, 1.0, 0.0).normalized()), 0.999);
      } else {
        EXPECT_NEAR(gap(r.plan()), gap(initial), 1e-12);
      }
    }
  }
}

TEST(TeamPlanConsensus, BuffersOnlyNeighboursOfTheRoundAndClearsAfterEachIteration) {
  TeamPlanOptions options;
  options.iterations = 3;
  const CommunicationGraph line = CommunicationGraph::make(Topology::kLine, 3);
  TeamPlanConsensus robot(options, line, 0, 2);
  EXPECT_TRUE(robot.finished());
  EXPECT_THROW(robot.iterate(noObjective), std::logic_error);
  std::mt19937 rng(8);
  const TeamPlan mine = randomPlan(3, 2, 5.0, rng), theirs = randomPlan(3, 2, 5.0, rng);
  EXPECT_FALSE(robot.receive(1, 7, theirs));  // no round yet
  robot.start(7, mine);
  EXPECT_FALSE(robot.receive(1, 6, theirs));           // an old round
  EXPECT_FALSE(robot.receive(2, 7, theirs));           // not a neighbour on the line
  EXPECT_FALSE(robot.receive(1, 7, TeamPlan(3, 3)));   // another shape
  EXPECT_TRUE(robot.receive(1, 7, mine));
  EXPECT_TRUE(robot.receive(1, 7, theirs));            // the latest wins
  const PlanIteration first = robot.iterate(noObjective);
  EXPECT_EQ(first.neighbours, 1);
  EXPECT_NEAR(first.disagreement, line.weight(0, 1) * planDistanceSquared(mine, theirs, options.gamma), 1e-9);
  const PlanIteration second = robot.iterate(noObjective);
  EXPECT_EQ(second.neighbours, 0);
  EXPECT_EQ(second.iteration, 1);
  EXPECT_EQ(robot.iteration(), 2);
  EXPECT_EQ(robot.round(), 7u);
  robot.iterate(noObjective);
  EXPECT_TRUE(robot.finished());
  EXPECT_THROW(robot.iterate(noObjective), std::logic_error);
  // Frontier mode: k_p = 0 executes the initial plan.
  options.iterations = 0;
  TeamPlanConsensus frontier(options, line, 1, 2);
  frontier.start(1, mine);
  EXPECT_TRUE(frontier.finished());
  EXPECT_EQ(frontier.ownTrajectory()[1].matrix(), mine.pose(1, 1).matrix());
  EXPECT_THROW(frontier.start(2, TeamPlan(2, 2)), std::invalid_argument);
}

TEST(TeamPlanConsensus, StepsAreCappedAndEgocentricPlansStayApart) {
  // A huge gradient moves a pose by max_step; with eps_p = gamma_q = 0 (egocentric) the
  // other rows never move.
  TeamPlanOptions options;
  options.consensus_step = 0.0;
  options.overlap_weight = 0.0;
  options.max_step = 0.5;
  TeamPlanConsensus robot(options, CommunicationGraph::make(Topology::kFull, 2), 0, 1);
  TeamPlan plan(2, 1);
  plan.pose(1, 0) = planar(3.0, 0.0, 0.0);
  robot.start(1, plan);
  robot.receive(1, 1, TeamPlan(2, 1));
  robot.iterate([](const std::vector<Eigen::Isometry3d>&) {
    return std::vector<se3::Vector6d>{(se3::Vector6d() << 1e6, 0, 0, 0, 0, 0).finished()};
  });
  EXPECT_NEAR(robot.plan().pose(0, 0).translation().x(), 0.5, 1e-12);
  EXPECT_EQ(robot.plan().pose(1, 0).matrix(), plan.pose(1, 0).matrix());
}

TEST(ViewpointGradient, IsTheViewpointObjectivesGradientAndFrontierPlansStartTheRound) {
  std::mt19937 rng(13);
  test_maps::TestMap map;
  test_maps::randomMap(map, rng);
  ViewpointOptimizerOptions options = teamViewpointOptions();
  options.information.band = map.band;
  ViewpointOptimizer optimizer(options);
  optimizer.prepare(map.tree, map.grid);
  const TrajectoryGradient gradient = viewpointGradient(optimizer);
  const std::vector<Eigen::Isometry3d> poses{planar(-2.0, 0.5, 0.3), planar(1.0, -1.0, 2.0)};
  const std::vector<se3::Vector6d> g = gradient(poses);
  const TrajectoryEvaluation e = optimizer.evaluate(poses, true);
  ASSERT_EQ(g.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(e.poses[k].viewpoints, 0);
    EXPECT_GT(g[k].norm(), 0.0);
    EXPECT_EQ(g[k], e.poses[k].gradient);
  }
  EXPECT_EQ(e.overlap, 0.0);
  ViewpointOptimizer single{ViewpointOptimizerOptions()};  // Sec. 5.5: gamma_q = 1
  EXPECT_THROW(viewpointGradient(single), std::invalid_argument);

  // Line 1 for two robots on this map, and one far outside it.
  ExplorationOptions exploration;
  exploration.objective = ExplorationObjective::kFrontier;
  const std::vector<Eigen::Isometry3d> team{planar(-4.0, 0.0, 0.0), planar(4.0, 2.0, 0.0), planar(500.0, 0.0, 1.0)};
  const SensorPattern pattern = options.information.pattern;
  const TeamPlan plan = frontierTeamPlan(map.tree, map.grid, team, pattern, exploration, 5);
  ASSERT_EQ(plan.robots(), 3);
  ASSERT_EQ(plan.horizon(), 5);
  for (int l = 0; l < 2; ++l) {
    const ExplorationPlan e = planExploration(map.tree, map.grid, team[l].translation().head<2>(), pattern, exploration);
    ASSERT_GE(e.best, 0);
    EXPECT_LT((plan.pose(l, 4).translation().head<2>() - e.candidates[e.best].path.back()).norm(), 1e-9);
  }
  for (int tau = 0; tau < 5; ++tau) EXPECT_EQ(plan.pose(2, tau).matrix(), team[2].matrix());
}

TEST(FrontierTeamPlan, RobotsStandingTogetherTakeFrontiersApartWithASeparation) {
  // A corridor 12 m x 2 m between walls: its two open ends are the only frontiers, the
  // east one nearer to both robots.
  test_maps::TestMap map;
  map.explore(-6.0, -1.0, 6.0, 1.0, 3);
  for (const double y : {-1.4, 1.0})
    map.observe(Eigen::AlignedBox3d(Eigen::Vector3d(-6.0, y, 0.0), Eigen::Vector3d(6.0, y + 0.4, 1.6)),
                test_maps::kWall, 3);
  map.project();
  ExplorationOptions exploration;
  exploration.objective = ExplorationObjective::kFrontier;
  exploration.path.robot_radius = 0.3;
  const SensorPattern pattern = SensorPattern::lidar(16, M_PI / 2, 1, 0.0, 0.0, 6.0);
  const std::vector<Eigen::Isometry3d> team{planar(1.0, 0.0, 0.0), planar(1.2, 0.0, 0.0)};
  auto end_x = [](const TeamPlan& plan, int l) { return plan.pose(l, 4).translation().x(); };

  const TeamPlan as_printed = frontierTeamPlan(map.tree, map.grid, team, pattern, exploration, 5);
  EXPECT_GT(end_x(as_printed, 0), 4.0);
  EXPECT_GT(end_x(as_printed, 1), 4.0);  // both head east

  const TeamPlan apart = frontierTeamPlan(map.tree, map.grid, team, pattern, exploration, 5, 3.0);
  EXPECT_GT(end_x(apart, 0), 4.0);  // the first in team order keeps its best
  EXPECT_LT(end_x(apart, 1), -4.0);

  // Only one frontier left (the west end walled off): both take it.
  map.observe(Eigen::AlignedBox3d(Eigen::Vector3d(-6.0, -1.0, 0.0), Eigen::Vector3d(-5.6, 1.0, 1.6)),
              test_maps::kWall, 3);
  map.project();
  const TeamPlan one = frontierTeamPlan(map.tree, map.grid, team, pattern, exploration, 5, 3.0);
  EXPECT_GT(end_x(one, 0), 4.0);
  EXPECT_GT(end_x(one, 1), 4.0);
}

}  // namespace
}  // namespace roam
