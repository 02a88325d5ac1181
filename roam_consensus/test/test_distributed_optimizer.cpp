// Alg. 5 on the manifolds of roam_consensus, with the leading-eigenvector example of
// Fig. 6.2, and the communication graphs whose weights it uses.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>

#include "roam_consensus/distributed_optimizer.h"
#include "roam_consensus/euclidean_space.h"
#include "roam_consensus/se3_product.h"
#include "roam_consensus/sphere.h"

namespace roam {
namespace {

Eigen::Vector2d unit(double degrees) {
  const double a = degrees * M_PI / 180.0;
  return Eigen::Vector2d(std::cos(a), std::sin(a));
}

/// n samples of a 2-D Gaussian with standard deviations (major, minor), major axis at `degrees`.
Eigen::MatrixXd samples(int n, double degrees, double major, double minor, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::Matrix2d R;
  R.col(0) = unit(degrees);
  R.col(1) = unit(degrees + 90.0);
  Eigen::MatrixXd Z(n, 2);
  for (int k = 0; k < n; ++k) Z.row(k) = (R * Eigen::Vector2d(major * g(rng), minor * g(rng))).transpose();
  return Z;
}

Eigen::Vector2d leadingEigenvector(const Eigen::Matrix2d& C) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(C);
  return solver.eigenvectors().col(1);  // ascending eigenvalues
}

double angleBetweenAxes(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return std::acos(std::min(1.0, std::fabs(a.dot(b)) / (a.norm() * b.norm())));
}

struct EigenvectorProblem {
  std::vector<Eigen::Matrix2d> covariance;  ///< C_i = Z_i^T Z_i / N of (6.4), N all samples
  Eigen::Vector2d global;                   ///< leading eigenvector of Z^T Z
  explicit EigenvectorProblem(uint32_t seed) {
    std::mt19937 rng(seed);
    const Eigen::MatrixXd Z1 = samples(300, 0.0, 3.0, 1.0, rng), Z2 = samples(300, 70.0, 3.0, 1.0, rng);
    const double N = 600.0;
    covariance = {Z1.transpose() * Z1 / N, Z2.transpose() * Z2 / N};
    global = leadingEigenvector(covariance[0] + covariance[1]);
  }
  /// grad f^i on S^1 for f^i(x) = (Z_i x)^T Z_i x / N.
  Eigen::VectorXd gradient(int i, const Eigen::VectorXd& x) const {
    const Eigen::VectorXd g = 2.0 * covariance[i] * x;
    return Sphere::project(x, g);
  }
};

TEST(DistributedRiemannianOptimizer, TwoAgentsOnTheCircleFindTheLeadingEigenvectorOfAllData) {
  // Fig. 6.2: each agent holds half of Z; neither half's leading eigenvector is Z's.
  const EigenvectorProblem problem(7);
  for (int i = 0; i < 2; ++i)
    ASSERT_GT(angleBetweenAxes(leadingEigenvector(problem.covariance[i]), problem.global), 0.3);

  const Sphere circle;
  const CommunicationGraph graph = CommunicationGraph::make(Topology::kFull, 2);
  DistributedOptimizerOptions options;
  options.consensus_step = 0.5;
  options.gradient_step = 0.5;
  DistributedRiemannianOptimizer<Eigen::VectorXd, Eigen::VectorXd> alg5(circle, graph, options);
  std::vector<Eigen::VectorXd> x{unit(80.0), unit(-10.0)};
  const double phi0 = aggregateDistance(circle, graph, x);
  for (int k = 0; k < 20000; ++k)
    alg5.iterate(x, [&](int i, const Eigen::VectorXd& xi) { return problem.gradient(i, xi); });
  for (const Eigen::VectorXd& xi : x) {
    EXPECT_NEAR(xi.norm(), 1.0, 1e-12);  // Exp keeps the states on S^1
    EXPECT_LT(angleBetweenAxes(xi, problem.global), 2e-3);
  }
  EXPECT_LT(aggregateDistance(circle, graph, x), 1e-6 * phi0);

  // Without the consensus step each agent finds its own half's eigenvector instead.
  options.consensus_step = 0.0;
  DistributedRiemannianOptimizer<Eigen::VectorXd, Eigen::VectorXd> alone(circle, graph, options);
  std::vector<Eigen::VectorXd> y{unit(80.0), unit(-10.0)};
  for (int k = 0; k < 20000; ++k)
    alone.iterate(y, [&](int i, const Eigen::VectorXd& yi) { return problem.gradient(i, yi); });
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(angleBetweenAxes(y[i], leadingEigenvector(problem.covariance[i])), 2e-3);
    EXPECT_GT(angleBetweenAxes(y[i], problem.global), 0.3);
  }
}

TEST(DistributedRiemannianOptimizer, EuclideanAgentsOnARingReachTheOptimumOfTheSum) {
  // f^i(x) = -|x - b_i|^2: the consensus optimum of (6.3) is the mean of the b_i.
  const EuclideanSpace space;
  const CommunicationGraph graph = CommunicationGraph::make(Topology::kRing, 5);
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  std::vector<Eigen::VectorXd> b, x;
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(3);
  for (int i = 0; i < 5; ++i) {
    b.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)) * 4.0);
    x.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)) * 10.0);
    mean += b.back() / 5.0;
  }
  DistributedOptimizerOptions options;
  options.consensus_step = 0.8;
  options.gradient_step = 0.4;
  DistributedRiemannianOptimizer<Eigen::VectorXd, Eigen::VectorXd> alg5(space, graph, options);
  for (int k = 0; k < 20000; ++k)
    alg5.iterate(x, [&](int i, const Eigen::VectorXd& xi) -> Eigen::VectorXd { return -2.0 * (xi - b[i]); });
  for (const Eigen::VectorXd& xi : x) EXPECT_LT((xi - mean).norm(), 2e-3);
  EXPECT_EQ(alg5.iteration(), 20000);
}

TEST(Sphere, ExpAndLogAreInverse) {
  const Sphere s;
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd x(3), y(3);
    x << g(rng), g(rng), g(rng);
    y << g(rng), g(rng), g(rng);
    x.normalize();
    y.normalize();
    const Eigen::VectorXd v = s.log(x, y);
    EXPECT_NEAR(v.dot(x), 0.0, 1e-12);  // tangent at x
    EXPECT_NEAR(v.norm(), std::acos(x.dot(y)), 1e-9);
    EXPECT_LT((s.exp(x, v) - y).norm(), 1e-9);
  }
}

se3::Vector6d randomTwist(std::mt19937& rng, double scale) {
  std::normal_distribution<double> g;
  se3::Vector6d xi;
  for (int k = 0; k < 6; ++k) xi(k) = scale * g(rng);
  return xi;
}

TEST(Se3Product, ConsensusDirectionIsMinusHalfTheGradientOfTheDistance) {
  // Alg. 7 line 5's J_l^-T(xi) Gamma xi against central differences of d^2 (Sec. 6.5)
  // under X exp(psi^).
  const Se3Product plans;
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d X = se3::expSE3(randomTwist(rng, 1.0)), Y = se3::expSE3(randomTwist(rng, 1.0));
    const se3::Vector6d direction = poseConsensusDirection(X, Y, plans.gamma());
    for (int axis = 0; axis < 6; ++axis) {
      const double h = 1e-6;
      const double up = poseDistanceSquared(X * se3::expSE3(se3::Vector6d::Unit(axis) * h), Y, plans.gamma());
      const double down = poseDistanceSquared(X * se3::expSE3(se3::Vector6d::Unit(axis) * -h), Y, plans.gamma());
      EXPECT_NEAR(direction(axis), -0.25 * (up - down) / h, 1e-5 * (1.0 + direction.norm())) << "axis " << axis;
    }
  }
}

TEST(Se3Product, ExpOfLogReachesTheOtherPlanAndDistanceSumsPoses) {
  const Se3Product plans;
  std::mt19937 rng(10);
  std::vector<Eigen::Isometry3d> x, y;
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    x.push_back(se3::expSE3(randomTwist(rng, 1.0)));
    y.push_back(se3::expSE3(randomTwist(rng, 1.0)));
    sum += poseDistanceSquared(x.back(), y.back(), plans.gamma());
  }
  const std::vector<Eigen::Isometry3d> z = plans.exp(x, plans.log(x, y));
  for (int k = 0; k < 4; ++k) EXPECT_LT((z[k].matrix() - y[k].matrix()).norm(), 1e-9);
  EXPECT_NEAR(plans.distanceSquared(x, y), sum, 1e-12);
  EXPECT_NEAR(plans.distanceSquared(x, x), 0.0, 1e-20);
}

TEST(Se3Product, ConsensusOnPlansOfThreeAgentsAgrees) {
  const Se3Product plans;
  const CommunicationGraph graph = CommunicationGraph::make(Topology::kLine, 3);
  std::mt19937 rng(11);
  std::vector<std::vector<Eigen::Isometry3d>> x(3);
  for (auto& p : x)
    for (int k = 0; k < 5; ++k) p.push_back(se3::expSE3(randomTwist(rng, 0.5)));
  DistributedOptimizerOptions options;
  options.consensus_step = 0.5;
  DistributedRiemannianOptimizer<std::vector<Eigen::Isometry3d>, Eigen::VectorXd> alg5(plans, graph, options);
  const double phi0 = aggregateDistance(plans, graph, x);
  double previous = phi0;
  // Gamma = 0.1 on rotations scales their consensus direction too: they agree ~10x
  // more slowly than positions (about 3% of phi per iteration here).
  for (int k = 0; k < 500; ++k) {
    alg5.iterate(x, [&](int, const std::vector<Eigen::Isometry3d>& p) { return plans.zero(p); });
    const double phi = aggregateDistance(plans, graph, x);
    EXPECT_LE(phi, previous * (1.0 + 1e-9));
    previous = phi;
  }
  EXPECT_LT(previous, 1e-7 * phi0);
}

TEST(CommunicationGraph, MetropolisWeightsAreSymmetricAndRowStochastic) {
  for (Topology t : {Topology::kFull, Topology::kHierarchical, Topology::kRing, Topology::kLine})
    for (int n : {1, 2, 3, 6}) {
      const CommunicationGraph g = CommunicationGraph::make(t, n);
      EXPECT_TRUE(g.connected());
      for (int i = 0; i < n; ++i) {
        double row = 0.0;
        for (int j = 0; j < n; ++j) {
          EXPECT_DOUBLE_EQ(g.weight(i, j), g.weight(j, i));
          EXPECT_GE(g.weight(i, j), 0.0);
          EXPECT_EQ(g.weight(i, j) > 0.0 && i != j, g.adjacent(i, j));
          row += g.weight(i, j);
        }
        EXPECT_NEAR(row, 1.0, 1e-12);
      }
    }
  // Line 0-1-2: degrees 1, 2, 1.
  const CommunicationGraph line = CommunicationGraph::make(Topology::kLine, 3);
  EXPECT_DOUBLE_EQ(line.weight(0, 1), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(line.weight(0, 0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(line.weight(1, 1), 1.0 / 3.0);
  EXPECT_EQ(line.weight(0, 2), 0.0);
  // Six robots in two groups of three: leaders 0 and 3.
  const CommunicationGraph h = CommunicationGraph::make(Topology::kHierarchical, 6);
  EXPECT_EQ(h.neighbours(0), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(h.neighbours(3), (std::vector<int>{0, 4, 5}));
  EXPECT_EQ(h.neighbours(4), (std::vector<int>{3}));
  EXPECT_EQ(CommunicationGraph::make(Topology::kRing, 6).neighbours(0), (std::vector<int>{1, 5}));
  EXPECT_FALSE(CommunicationGraph(3, {{0, 1}}).connected());
  EXPECT_THROW(CommunicationGraph(3, {{0, 1}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(CommunicationGraph(3, {{0, 3}}), std::invalid_argument);
  EXPECT_THROW(topologyFromString("star"), std::invalid_argument);
  EXPECT_EQ(topologyFromString("hierarchical"), Topology::kHierarchical);
}

}  // namespace
}  // namespace roam
