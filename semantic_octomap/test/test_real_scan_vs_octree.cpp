// Real data: OctoMap's 3-D laser scan, every point labelled class 1, gives leaf for
// leaf the occupancy of octomap::OcTree with the same parameters.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <cmath>

#include "semantic_octomap/xyz_scan_file.h"
#include "test_helpers.h"

namespace roam {
namespace {

struct Comparison {
  size_t compared = 0;
  size_t mismatched = 0;
};

// Every leaf of `a` must find a node in `b` at its key with the same log-odds.
template <class TreeA, class TreeB>
void compareLeaves(const TreeA& a, const TreeB& b, Comparison& c) {
  for (auto it = a.begin_leafs(), end = a.end_leafs(); it != end; ++it) {
    ++c.compared;
    const auto* other = b.search(it.getKey());
    if (other == nullptr || std::fabs(other->getLogOdds() - it->getLogOdds()) > 1e-4) ++c.mismatched;
  }
}

class RealScan : public ::testing::TestWithParam<std::tuple<double, InsertionMode, double>> {
 protected:
  // The scan is read once for all cases; a missing ../shared fails every case loudly.
  static void SetUpTestSuite() {
    try {
      points_ = new std::vector<octomap::point3d>(readXyzScanFile(test::sharedDir() + "/data/octomap_scan.dat.bz2"));
    } catch (const std::exception& e) {
      error_ = new std::string(e.what());
    }
  }
  static void TearDownTestSuite() {
    delete points_;
    delete error_;
    points_ = nullptr;
    error_ = nullptr;
  }
  void SetUp() override {
    if (error_) FAIL() << "cannot read the real scan (../shared beside the repository): " << *error_;
  }
  static std::vector<octomap::point3d>* points_;
  static std::string* error_;
};
std::vector<octomap::point3d>* RealScan::points_ = nullptr;
std::string* RealScan::error_ = nullptr;

TEST_P(RealScan, LeafForLeafEqualToOctree) {
  const auto [resolution, mode, max_range] = GetParam();
  ASSERT_EQ(points_->size(), 88206u);

  octomap::OcTree reference(resolution);
  octomap::Pointcloud scan;
  for (const auto& p : *points_) scan.push_back(p);
  reference.insertPointCloud(scan, octomap::point3d(0, 0, 0), max_range, false, mode == InsertionMode::kFast);

  SemanticOcTreeOptions options;  // one class: the defaults must be OcTree's
  options.resolution = resolution;
  SemanticOcTree tree(options);
  LabelledCloud cloud;
  for (const auto& p : *points_) cloud.push_back(p, 1);
  LabelledCloudIntegrator integrator(InsertionOptions{mode, max_range});
  const InsertionReport report = integrator.integrate(tree, cloud, octomap::point3d(0, 0, 0));
  EXPECT_EQ(report.skipped(), 0u);

  Comparison forward, backward;
  compareLeaves(reference, tree, forward);
  compareLeaves(tree, reference, backward);
  EXPECT_EQ(forward.mismatched, 0u) << "of " << forward.compared << " OcTree leaves";
  EXPECT_EQ(backward.mismatched, 0u) << "of " << backward.compared << " semantic leaves";
  EXPECT_GT(forward.compared, 1000u);
  // Same known volume: nothing observed by one tree is missing from the other.
  double volume_a = 0, volume_b = 0;
  for (auto it = reference.begin_leafs(); it != reference.end_leafs(); ++it) volume_a += std::pow(it.getSize(), 3);
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) volume_b += std::pow(it.getSize(), 3);
  EXPECT_NEAR(volume_a, volume_b, 1e-6 * volume_a);
}

INSTANTIATE_TEST_SUITE_P(
    ResolutionsAndModes, RealScan,
    ::testing::Values(std::make_tuple(0.1, InsertionMode::kExact, -1.0), std::make_tuple(0.1, InsertionMode::kFast, -1.0),
                      std::make_tuple(0.2, InsertionMode::kExact, -1.0), std::make_tuple(0.2, InsertionMode::kFast, -1.0),
                      std::make_tuple(0.2, InsertionMode::kExact, 5.0), std::make_tuple(0.2, InsertionMode::kFast, 5.0)),
    [](const ::testing::TestParamInfo<RealScan::ParamType>& info) {
      const int cm = static_cast<int>(std::round(std::get<0>(info.param) * 100));
      return std::string(std::get<1>(info.param) == InsertionMode::kExact ? "exact" : "fast") + "_" +
             std::to_string(cm) + "cm" + (std::get<2>(info.param) > 0 ? "_range5m" : "");
    });

}  // namespace
}  // namespace roam
