#include <gtest/gtest.h>

#include "roam_experiments/experiment_options.h"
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
    std::vector<SemanticClass> classes;
    for (uint16_t id = 1; id <= 7; ++id) classes.push_back({id, "c" + std::to_string(id), {0, 0, 0}});
    ExperimentSetup setup;  // the planar fan of the 2-D experiments
    setup.budget = 6.0;
    options = experimentOptions(setup, ClassPalette(classes), world);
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

TEST_F(ExplorationLoopTest, TheGradientRunUsesTheObjectivesWeights) {
  // run_exploration's --overlap-weight: without the overlap term (5.11) the poses no
  // longer push each other apart, the robot drives elsewhere; Frontier ignores it.
  ExplorationLoopOptions without_overlap = options;
  without_overlap.optimizer.objective.overlap_weight = 0.0;
  const ExplorationRun with = runExploration(world, clearance, start, Method::kGradient, options, 4);
  const ExplorationRun without = runExploration(world, clearance, start, Method::kGradient, without_overlap, 4);
  EXPECT_NE(with.mean_clearance, without.mean_clearance);
  EXPECT_EQ(runExploration(world, clearance, start, Method::kFrontier, options, 4).mean_clearance,
            runExploration(world, clearance, start, Method::kFrontier, without_overlap, 4).mean_clearance);
}

TEST_F(ExplorationLoopTest, OnABinaryMapSsmiIsFsmi) {
  // With one class SSMI (Prop. 3) reduces to the binary occupancy information: the two
  // objectives choose the same paths and the runs agree sample by sample.
  ExperimentSetup setup;
  setup.binary = true;
  setup.budget = 6.0;
  options = experimentOptions(setup, ClassPalette(), world);
  const ExplorationRun ssmi = runExploration(world, clearance, start, Method::kSsmi, options, 2);
  const ExplorationRun fsmi = runExploration(world, clearance, start, Method::kFsmi, options, 2);
  ASSERT_EQ(ssmi.samples.size(), fsmi.samples.size());
  for (size_t i = 0; i < ssmi.samples.size(); ++i)
    EXPECT_EQ(ssmi.samples[i].metrics.known_voxels, fsmi.samples[i].metrics.known_voxels) << i;
}

TEST_F(ExplorationLoopTest, TheCameraMapsTheClassesOfTheWorld) {
  std::vector<SemanticClass> classes;
  for (uint16_t id = 1; id <= 7; ++id) classes.push_back({id, "c" + std::to_string(id), {0, 0, 0}});
  ExperimentSetup setup;
  setup.sensor = ExperimentSetup::Sensor::kCamera;
  setup.camera_width = 40;
  setup.camera_height = 30;
  setup.traversable_classes = {1};  // the office's floor
  setup.budget = 4.0;
  options = experimentOptions(setup, ClassPalette(classes), world);
  const ExplorationRun run = runExploration(world, clearance, start, Method::kSsmi, options, 3);
  const sim::MapMetrics& last = run.samples.back().metrics;
  EXPECT_GT(last.ground_coverage, run.samples.front().metrics.ground_coverage + 0.05);
  const sim::ClassScores* wall = last.scoresOf(2);
  ASSERT_NE(wall, nullptr);
  EXPECT_GT(wall->predicted, 100u);
  EXPECT_GT(wall->precision(), 0.8);  // 5 % mislabels, 0.1 m range noise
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
