// LabelledCloudIntegrator: bad points, one update per voxel, majority labels, ranges.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <cmath>
#include <limits>

#include "semantic_octomap/morton.h"
#include "test_helpers.h"

namespace roam {
namespace {

using octomap::point3d;

// The voxel value after `hits` single hits of `label` on the prior.
SemanticLogOdds afterHits(const SemanticOcTree& tree, std::initializer_list<uint16_t> labels) {
  SemanticLogOdds s = tree.prior();
  for (uint16_t l : labels) s.integrateHit(l, tree.model());
  return s;
}

TEST(LabelledCloudIntegrator, SkipsAndCountsBadPoints) {
  SemanticOcTree tree(test::makeOptions(3, 3, 0.1));
  LabelledCloud cloud;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  cloud.push_back(point3d(1.0f, 0.0f, 0.0f), 1);
  cloud.push_back(point3d(nan, 0.0f, 0.0f), 1);
  cloud.push_back(point3d(0.0f, inf, 0.0f), 2);
  cloud.push_back(point3d(0.0f, 0.0f, -inf), 2);
  cloud.push_back(point3d(1e7f, 0.0f, 0.0f), 2);  // beyond the key range at 0.1 m
  cloud.push_back(point3d(0.0f, 1.0f, 0.0f), 9);  // not in the palette
  cloud.push_back(point3d(0.0f, 2.0f, 0.0f), 3);
  LabelledCloudIntegrator integrator(InsertionOptions{InsertionMode::kExact, -1.0});
  const InsertionReport r = integrator.integrate(tree, cloud, point3d(0, 0, 0));
  EXPECT_EQ(r.points, 7u);
  EXPECT_EQ(r.inserted, 2u);
  EXPECT_EQ(r.skipped_nonfinite, 3u);
  EXPECT_EQ(r.skipped_out_of_bounds, 1u);
  EXPECT_EQ(r.skipped_unknown_class, 1u);
  EXPECT_EQ(r.skipped(), 5u);
  EXPECT_EQ(r.occupied_voxels, 2u);
  EXPECT_EQ(tree.search(1.0, 0.0, 0.0)->semantics(), afterHits(tree, {1}));
  EXPECT_EQ(tree.search(0.0, 2.0, 0.0)->semantics(), afterHits(tree, {3}));
  EXPECT_EQ(tree.search(0.0, 1.0, 0.0)->semantics().size(), 0);  // carved free by the ray to (0, 2, 0)
}

TEST(LabelledCloudIntegrator, InvalidOriginDropsTheCloud) {
  SemanticOcTree tree(test::makeOptions(3, 3));
  LabelledCloud cloud;
  cloud.push_back(point3d(1, 1, 1), 1);
  LabelledCloudIntegrator integrator;
  const InsertionReport r = integrator.integrate(tree, cloud, point3d(std::nanf(""), 0, 0));
  EXPECT_FALSE(r.sensor_origin_valid);
  EXPECT_EQ(tree.size(), 0u);
  cloud.labels.pop_back();
  EXPECT_THROW(integrator.integrate(tree, cloud, point3d(0, 0, 0)), std::invalid_argument);
}

class BothModes : public ::testing::TestWithParam<InsertionMode> {};

TEST_P(BothModes, EachVoxelOnceWithTheMajorityLabel) {
  SemanticOcTree tree(test::makeOptions(4, 3, 0.2));
  LabelledCloud cloud;
  // Five points in one voxel, labels 3, 2, 3, 4, 3: one update with label 3, and the mean colour.
  const uint16_t labels[] = {3, 2, 3, 4, 3};
  for (int i = 0; i < 5; ++i) cloud.push_back(point3d(2.01f + 0.03f * i, 0.05f, 0.05f), labels[i], {static_cast<uint8_t>(10 * i), 100, 200});
  // A tie between 4 and 2 in another voxel: the smaller id wins.
  cloud.push_back(point3d(0.05f, 3.05f, 0.05f), 4);
  cloud.push_back(point3d(0.06f, 3.06f, 0.05f), 2);
  cloud.colours.resize(cloud.size(), {0, 0, 0});
  LabelledCloudIntegrator integrator(InsertionOptions{GetParam(), -1.0});
  const InsertionReport r = integrator.integrate(tree, cloud, point3d(0.05f, 0.05f, 0.05f));
  EXPECT_EQ(r.occupied_voxels, 2u);
  const SemanticOcTreeNode* end = tree.search(2.05, 0.05, 0.05);
  ASSERT_NE(end, nullptr);
  EXPECT_EQ(end->semantics(), afterHits(tree, {3}));
  EXPECT_TRUE(end->isColourSet());
  EXPECT_EQ(end->colour(), (Rgb{20, 100, 200}));
  EXPECT_EQ(tree.search(0.05, 3.05, 0.05)->semantics(), afterHits(tree, {2}));
  // The ray's voxels were observed free exactly once.
  SemanticLogOdds free_once = tree.prior();
  free_once.integrateMiss(tree.model());
  EXPECT_EQ(tree.search(1.05, 0.05, 0.05)->semantics(), free_once);
  EXPECT_EQ(tree.search(0.05, 1.45, 0.05)->semantics(), free_once);
}

TEST_P(BothModes, OccupiedWinsOverFree) {
  SemanticOcTree tree(test::makeOptions(2, 2, 0.2));
  LabelledCloud cloud;
  cloud.push_back(point3d(1.05f, 0.05f, 0.05f), 1);  // end point ...
  cloud.push_back(point3d(3.05f, 0.05f, 0.05f), 2);  // ... on the ray of this one
  LabelledCloudIntegrator integrator(InsertionOptions{GetParam(), -1.0});
  const InsertionReport r = integrator.integrate(tree, cloud, point3d(0.05f, 0.05f, 0.05f));
  EXPECT_EQ(tree.search(1.05, 0.05, 0.05)->semantics(), afterHits(tree, {1}));
  EXPECT_EQ(r.occupied_voxels, 2u);
  EXPECT_EQ(r.free_voxels, 14u);  // voxels 0..14 along x (the ray stops before its end), but not x = 1.05
}

TEST_P(BothModes, MaxRangeClipsToAFreeRay) {
  SemanticOcTree tree(test::makeOptions(2, 2, 0.2));
  LabelledCloud cloud;
  cloud.push_back(point3d(8.05f, 0.05f, 0.05f), 1);
  LabelledCloudIntegrator integrator(InsertionOptions{GetParam(), 4.0});
  const InsertionReport r = integrator.integrate(tree, cloud, point3d(0.05f, 0.05f, 0.05f));
  EXPECT_EQ(r.clipped, 1u);
  EXPECT_EQ(r.occupied_voxels, 0u);
  EXPECT_EQ(tree.search(8.05, 0.05, 0.05), nullptr);  // never observed
  EXPECT_EQ(tree.search(6.05, 0.05, 0.05), nullptr);
  ASSERT_NE(tree.search(3.05, 0.05, 0.05), nullptr);
  EXPECT_LT(tree.search(3.05, 0.05, 0.05)->getLogOdds(), 0.0f);
}

TEST_P(BothModes, ClassZeroIsAFreeRay) {
  SemanticOcTree tree(test::makeOptions(2, 2, 0.2));
  LabelledCloud cloud;
  cloud.push_back(point3d(2.05f, 0.05f, 0.05f), kFreeClassId);
  cloud.push_back(point3d(0.05f, 9.05f, 0.05f), kFreeClassId);  // beyond max range: clipped
  LabelledCloudIntegrator integrator(InsertionOptions{GetParam(), 5.0});
  const InsertionReport r = integrator.integrate(tree, cloud, point3d(0.05f, 0.05f, 0.05f));
  EXPECT_EQ(r.free_rays, 1u);
  EXPECT_EQ(r.clipped, 1u);
  EXPECT_EQ(r.occupied_voxels, 0u);
  EXPECT_EQ(r.free_voxels, 10u + 25u - 1u);  // x: voxels 0..9; y: 0..24 up to 5 m; the origin voxel once
  EXPECT_EQ(tree.search(2.05, 0.05, 0.05), nullptr);  // the end itself is not observed
  EXPECT_LT(tree.search(1.85, 0.05, 0.05)->getLogOdds(), 0.0f);
  EXPECT_LT(tree.search(0.05, 4.85, 0.05)->getLogOdds(), 0.0f);
}

INSTANTIATE_TEST_SUITE_P(Modes, BothModes, ::testing::Values(InsertionMode::kExact, InsertionMode::kFast),
                         [](const ::testing::TestParamInfo<InsertionMode>& info) {
                           return info.param == InsertionMode::kExact ? "exact" : "fast";
                         });

// A cloud with many labels per voxel (more than the inline vote slots).
TEST(LabelledCloudIntegrator, MajorityWithManyLabelsInOneVoxel) {
  SemanticOcTree tree(test::makeOptions(8, 3, 0.5));
  LabelledCloud cloud;
  const uint16_t labels[] = {1, 2, 3, 4, 5, 6, 7, 7, 6, 7, 8};
  for (uint16_t l : labels) cloud.push_back(point3d(2.1f, 0.1f, 0.1f), l);
  LabelledCloudIntegrator integrator;
  integrator.integrate(tree, cloud, point3d(0.1f, 0.1f, 0.1f));
  EXPECT_EQ(tree.search(2.1, 0.1, 0.1)->semantics().mostLikelyClass(), 7);
}

TEST(LabelledCloudIntegrator, ModeNames) {
  EXPECT_EQ(insertionModeFromString("exact"), InsertionMode::kExact);
  EXPECT_EQ(insertionModeFromString("fast"), InsertionMode::kFast);
  EXPECT_THROW(insertionModeFromString("quick"), std::invalid_argument);
}

}  // namespace
}  // namespace roam
