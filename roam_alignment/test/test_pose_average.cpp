// The averaging filter: the SO(3) x R^3 mean of known poses, and the refusal to give
// an estimate while the window holds fewer than N poses or poses that disagree.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "roam_alignment/pose_average.h"

namespace roam {
namespace alignment {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Isometry3d pose(double x, double y, double z, const Eigen::Vector3d& rotation_vector) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  const double angle = rotation_vector.norm();
  if (angle > 0) p.linear() = Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

// A centre pose and pairs perturbed symmetrically about it (right-multiplied by
// exp(+w) and exp(-w)): the Karcher mean of each pair is the centre exactly.
const Eigen::Isometry3d kCentre = pose(1.0, -2.0, 0.3, Eigen::Vector3d(0.2, -0.4, 2.5));

Eigen::Isometry3d perturbed(const Eigen::Vector3d& dt, const Eigen::Vector3d& w) {
  Eigen::Isometry3d p = kCentre * pose(0, 0, 0, w);
  p.translation() = kCentre.translation() + dt;
  return p;
}

double angleBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(MeanPose, SymmetricPerturbationsAverageToTheCentre) {
  std::vector<Eigen::Isometry3d> poses;
  for (const Eigen::Vector3d& w : {Eigen::Vector3d(0.03, 0, 0), Eigen::Vector3d(0, 0.02, -0.01),
                                   Eigen::Vector3d(0.01, 0.01, 0.04)}) {
    poses.push_back(perturbed(Eigen::Vector3d(0.01, 0, 0), w));
    poses.push_back(perturbed(Eigen::Vector3d(-0.01, 0, 0), -w));
  }
  const Eigen::Isometry3d mean = meanPose(poses);
  EXPECT_LT((mean.translation() - kCentre.translation()).norm(), 1e-12);
  EXPECT_LT(angleBetween(mean, kCentre), 1e-9);
  EXPECT_LT((mean.linear() * mean.linear().transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  const PoseSpread spread = spreadAbout(poses, mean);
  EXPECT_NEAR(spread.position, 0.01, 1e-12);
  EXPECT_NEAR(spread.angle, Eigen::Vector3d(0.01, 0.01, 0.04).norm(), 1e-9);
}

TEST(MeanPose, RotationsAcrossPiAverageOnTheSphereNotInTheMatrices) {
  // Yaw 179 deg and -179 deg: the mean is 180 deg; averaging matrices or angles
  // would give 0.
  const Eigen::Isometry3d a = pose(0, 0, 0, Eigen::Vector3d(0, 0, 179 * kDeg));
  const Eigen::Isometry3d b = pose(0, 0, 0, Eigen::Vector3d(0, 0, -179 * kDeg));
  const Eigen::Isometry3d mean = meanPose({a, b});
  EXPECT_LT(angleBetween(mean, pose(0, 0, 0, Eigen::Vector3d(0, 0, M_PI))), 1e-9);
  EXPECT_THROW(meanPose({}), std::invalid_argument);
}

PoseAveragerOptions options(int n) {
  PoseAveragerOptions o;
  o.num_samples = n;
  o.max_position_deviation = 0.05;
  o.max_angle_deviation = 2 * kDeg;
  return o;
}

TEST(PoseAverager, NoEstimateBeforeNPoses) {
  PoseAverager averager(options(4));
  for (int i = 0; i < 3; ++i) {
    averager.add(perturbed(Eigen::Vector3d(0.002 * i, 0, 0), Eigen::Vector3d::Zero()));
    EXPECT_FALSE(averager.estimate());
  }
  averager.add(perturbed(Eigen::Vector3d(0.006, 0, 0), Eigen::Vector3d::Zero()));
  ASSERT_TRUE(averager.estimate());
  EXPECT_NEAR(averager.estimate()->translation().x(), kCentre.translation().x() + 0.003, 1e-12);
}

TEST(PoseAverager, RefusesWhilePosesDisagreeAndRecoversWhenNNewOnesAgree) {
  PoseAverager averager(options(4));
  averager.add(perturbed(Eigen::Vector3d(0.15, 0, 0), Eigen::Vector3d::Zero()));  // 15 cm off: a bad sighting
  for (int i = 0; i < 3; ++i) {
    averager.add(perturbed(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
    EXPECT_FALSE(averager.estimate()) << "with the outlier among " << averager.size();
  }
  EXPECT_TRUE(averager.full());
  EXPECT_GT(averager.spread().position, 0.05);
  averager.add(perturbed(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));  // the outlier leaves the window
  ASSERT_TRUE(averager.estimate());
  EXPECT_LT((averager.estimate()->translation() - kCentre.translation()).norm(), 1e-12);
}

TEST(PoseAverager, RefusesAnAngleBeyondTheLimit) {
  PoseAverager averager(options(3));
  averager.add(perturbed(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 5 * kDeg)));
  averager.add(perturbed(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
  averager.add(perturbed(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
  EXPECT_FALSE(averager.estimate());
  EXPECT_GT(averager.spread().angle, 2 * kDeg);
  // Within the limit (1.5 deg off a mean 0.5 deg away) the same three agree.
  averager.clear();
  EXPECT_EQ(averager.size(), 0u);
  averager.add(perturbed(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1.5 * kDeg)));
  averager.add(perturbed(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
  averager.add(perturbed(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
  ASSERT_TRUE(averager.estimate());
  EXPECT_LT(angleBetween(*averager.estimate(), perturbed(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 0.5 * kDeg))),
            1e-9);
}

TEST(PoseAverager, OptionsAreChecked) {
  PoseAveragerOptions o;
  o.num_samples = 0;
  EXPECT_THROW(PoseAverager{o}, std::invalid_argument);
  o = {};
  o.max_position_deviation = 0;
  EXPECT_THROW(PoseAverager{o}, std::invalid_argument);
  o = {};
  o.max_angle_deviation = NAN;
  EXPECT_THROW(PoseAverager{o}, std::invalid_argument);
}

}  // namespace
}  // namespace alignment
}  // namespace roam
