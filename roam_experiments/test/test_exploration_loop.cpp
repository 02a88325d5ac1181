#include <gtest/gtest.h>

#include "roam_experiments/exploration_loop.h"
#include "roam_sim/world_loader.h"

namespace roam {
namespace experiments {
namespace {

// The smallest procedural office (12 m, 2 m doors) with the planar fan of the 2-D
// experiments; 6 m of travel per run keeps the test quick.
class ExplorationLoopTest : public ::testing::Test {
 protected:
  ExplorationLoopTest()
      : world(sim::loadWorld(spec()).world), clearance(world, ClearanceOptions()) {
    options.budget = 6.0;
    options.sensor.camera = planarFan(64, M_PI / 2, 10.0);
    options.planner_pattern = plannerPattern(options.sensor.camera, 32, 1);
    for (uint16_t id = 1; id <= 7; ++id) {
      options.sensor.appearance.classes.push_back({id, {{0, 0, 0}}});
      classes.push_back({id, "c" + std::to_string(id), {0, 0, 0}});
    }
    options.map.palette = ClassPalette(classes);
    options.supervisor.exploration.path.robot_radius = 0.45;
    options.supervisor.footprint_radius = 0.3;
    options.supervisor.exploration.min_goal_distance = 0.8;
    options.viewpoint_path.path = options.supervisor.exploration.path;
    options.metrics.min_corner = world.minCorner();
    options.metrics.max_corner = world.maxCorner();
    options.metrics.min_corner.z() = 0.4;
    options.metrics.max_corner.z() = 0.6;
    options.metrics.ground_max_z = 0.2;
    start = clearance.randomFreePoses(1, 0.6, 3).front();
  }
  static sim::WorldSpec spec() {
    sim::WorldSpec s;
    s.size = 12.0;
    s.door_width = 2.0;
    return s;
  }

  sim::VoxelWorld world;
  WorldClearance clearance;
  std::vector<SemanticClass> classes;
  ExplorationLoopOptions options;
  PlanarPose start;
};

TEST_F(ExplorationLoopTest, EveryMethodExploresAndLowersTheEntropy) {
  for (Method method : {Method::kFrontier, Method::kFsmi, Method::kSsmi, Method::kGradient}) {
    const ExplorationRun run = runExploration(world, clearance, start, method, options, 1);
    ASSERT_GE(run.samples.size(), 3u) << toString(method);
    const ExplorationSample& first = run.samples.front();
    const ExplorationSample& last = run.samples.back();
    EXPECT_EQ(first.distance, 0.0);
    EXPECT_GT(last.distance, 3.0) << toString(method);
    EXPECT_LE(last.distance, options.budget + 1e-9) << toString(method);
    EXPECT_GT(last.metrics.ground_coverage, first.metrics.ground_coverage + 0.05) << toString(method);
    EXPECT_LT(last.metrics.box_entropy, first.metrics.box_entropy - 0.05) << toString(method);
    for (size_t i = 1; i < run.samples.size(); ++i) {
      EXPECT_GE(run.samples[i].distance, run.samples[i - 1].distance);
      EXPECT_GE(run.samples[i].metrics.ground_coverage, run.samples[i - 1].metrics.ground_coverage - 0.02);
    }
    EXPECT_GE(run.mean_clearance, options.supervisor.footprint_radius) << toString(method);
  }
}

TEST_F(ExplorationLoopTest, TheSameSeedGivesTheSameRun) {
  const ExplorationRun a = runExploration(world, clearance, start, Method::kSsmi, options, 5);
  const ExplorationRun b = runExploration(world, clearance, start, Method::kSsmi, options, 5);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].distance, b.samples[i].distance);
    EXPECT_EQ(a.samples[i].metrics.box_entropy, b.samples[i].metrics.box_entropy);
    EXPECT_EQ(a.samples[i].metrics.known_voxels, b.samples[i].metrics.known_voxels);
  }
  EXPECT_EQ(a.mean_clearance, b.mean_clearance);
}

TEST_F(ExplorationLoopTest, RejectsBadOptions) {
  options.budget = 0.0;
  EXPECT_THROW(runExploration(world, clearance, start, Method::kSsmi, options, 1), std::invalid_argument);
  EXPECT_THROW(methodFromString("tare"), std::invalid_argument);
  EXPECT_EQ(methodFromString("gradient"), Method::kGradient);
}

}  // namespace
}  // namespace experiments
}  // namespace roam
