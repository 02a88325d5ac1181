// SO(3) / SE(3) algebra of Sec. 2.4 against its definitions: the matrix exponential
// series, Q_l's double series, and central finite differences of exp / log for every
// Jacobian, at small angles, ordinary ones and near pi.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "ssmi_planner/se3.h"

namespace roam {
namespace se3 {
namespace {

template <typename A, typename B>
double relativeError(const A& actual, const B& expected) {
  return (actual - expected).norm() / std::max(expected.norm(), 1e-300);
}

/// Unit axes, and rotation angles from 0 to just below pi: the Taylor branch (< 0.1),
/// both sides of its threshold, ordinary angles and the near-pi branch of log.
std::vector<double> testAngles() { return {0.0, 1e-9, 1e-5, 0.02, 0.0999, 0.1001, 0.7, 2.0, 3.0, 3.1, M_PI - 1e-3}; }

std::vector<Eigen::Vector3d> testAxes() {
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  std::vector<Eigen::Vector3d> axes = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, -2, 0.5).normalized()};
  for (int i = 0; i < 3; ++i) axes.push_back(Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized());
  return axes;
}

std::vector<Vector6d> testTwists() {
  std::vector<Vector6d> twists;
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.5);
  for (double angle : testAngles())
    for (const Eigen::Vector3d& axis : testAxes()) {
      Vector6d xi;
      xi << n(rng), n(rng), n(rng), angle * axis;
      twists.push_back(xi);
    }
  return twists;
}

/// sum_n A^n / n!, the definition of exp (Sec. 2.4).
Eigen::Matrix4d matrixExponential(const Eigen::Matrix4d& A) {
  Eigen::Matrix4d sum = Eigen::Matrix4d::Identity(), term = Eigen::Matrix4d::Identity();
  for (int n = 1; n < 60; ++n) {
    term = term * A / n;
    sum += term;
  }
  return sum;
}

/// Central differences of a map R^6 -> R^6 at 0.
Matrix6d numericJacobian(const std::function<Vector6d(const Vector6d&)>& f) {
  const double h = 1e-6;
  Matrix6d J;
  for (int i = 0; i < 6; ++i) {
    const Vector6d d = Vector6d::Unit(i) * h;
    J.col(i) = (f(d) - f(-d)) / (2 * h);
  }
  return J;
}

Eigen::Matrix3d numericJacobian3(const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& f) {
  const double h = 1e-6;
  Eigen::Matrix3d J;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d::Unit(i) * h;
    J.col(i) = (f(d) - f(-d)) / (2 * h);
  }
  return J;
}

TEST(Se3, HatVeeRoundTrip) {
  const Eigen::Vector3d t(0.3, -1.2, 2.0), v(-0.7, 0.4, 1.1);
  EXPECT_LT(relativeError(Eigen::Vector3d(hat(t) * v), Eigen::Vector3d(t.cross(v))), 1e-15);
  EXPECT_EQ(vee(hat(t)), t);
  Vector6d xi;
  xi << 1, 2, 3, 0.1, -0.2, 0.3;
  EXPECT_EQ(vee(hat(xi)), xi);
  EXPECT_EQ(hat(xi)(0, 3), 1.0);  // translation first
  EXPECT_EQ(hat(xi)(1, 0), 0.3);
}

TEST(Se3, ExpIsTheMatrixExponentialAndLogItsInverse) {
  for (const Vector6d& xi : testTwists()) {
    const Eigen::Isometry3d X = expSE3(xi);
    EXPECT_LT(relativeError(X.matrix(), matrixExponential(hat(xi))), 1e-12) << xi.transpose();
    EXPECT_LT((X.linear() * X.linear().transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_LT((logSE3(X) - xi).norm(), 1e-11 * std::max(1.0, xi.norm())) << xi.transpose();
    // exp(log(X)) = X
    EXPECT_LT((expSE3(logSE3(X)).matrix() - X.matrix()).norm(), 1e-12) << xi.transpose();
  }
}

TEST(Se3, LogAtAndNearPi) {
  for (const Eigen::Vector3d& axis : testAxes()) {
    for (double angle : {M_PI - 1e-8, M_PI - 1e-6, M_PI}) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      const Eigen::Vector3d theta = logSO3(R);
      EXPECT_NEAR(theta.norm(), angle, 1e-12);
      EXPECT_LT((expSO3(theta) - R).norm(), 1e-12);
      // Below pi the axis keeps its sign; at pi both signs are the same rotation.
      if (angle < M_PI) {
        EXPECT_LT((theta - angle * axis).norm(), 1e-9);
      }
    }
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(M_PI, axis).toRotationMatrix();
    X.translation() = Eigen::Vector3d(1.0, -2.0, 0.5);
    EXPECT_LT((expSE3(logSE3(X)).matrix() - X.matrix()).norm(), 1e-12);
  }
}

TEST(Se3, QIsTheDoubleSeriesOfSection24) {
  // Q_l(xi) = sum_{n,m} theta^n rho^ theta^m / (n + m + 2)!
  const Eigen::Vector3d rho(0.8, -1.1, 0.4);
  for (double angle : {0.0, 0.05, 1.3, 3.0})
    for (const Eigen::Vector3d& axis : testAxes()) {
      const Eigen::Vector3d theta = angle * axis;
      const Eigen::Matrix3d t = hat(theta), r = hat(rho);
      Eigen::Matrix3d series = Eigen::Matrix3d::Zero(), tn = Eigen::Matrix3d::Identity();
      for (int n = 0; n < 30; ++n, tn = tn * t) {
        Eigen::Matrix3d tm = Eigen::Matrix3d::Identity();
        for (int m = 0; n + m < 30; ++m, tm = tm * t) series += tn * r * tm / std::tgamma(n + m + 3.0);
      }
      const LeftJacobianQ Q(theta);
      EXPECT_LT(relativeError(Q(rho), series), 1e-12) << angle;
      const Eigen::Vector3d u(-0.3, 0.9, 1.7);
      EXPECT_LT(relativeError(Q.transposeTimes(rho, u), Eigen::Vector3d(Q(rho).transpose() * u)), 1e-13);
    }
}

TEST(Se3, LeftIsRightOfTheNegativeAndInversesAreInverses) {
  for (const Vector6d& xi : testTwists()) {
    const Eigen::Vector3d theta = xi.tail<3>();
    EXPECT_LT(relativeError(leftJacobianSO3(theta), rightJacobianSO3(-theta)), 1e-15);
    EXPECT_LT(relativeError(leftJacobianSE3(xi), rightJacobianSE3(-xi)), 1e-15);
    EXPECT_LT(relativeError(Matrix6d(rightJacobianSE3(xi) * rightJacobianInverseSE3(xi)), Matrix6d::Identity()), 1e-12);
    EXPECT_LT(relativeError(Matrix6d(leftJacobianSE3(xi) * leftJacobianInverseSE3(xi)), Matrix6d::Identity()), 1e-12);
    EXPECT_LT(relativeError(Eigen::Matrix3d(rightJacobianSO3(theta) * rightJacobianInverseSO3(theta)),
                            Eigen::Matrix3d::Identity()),
              1e-13);
    // J_l = Ad(exp(xi)) J_r
    EXPECT_LT(relativeError(leftJacobianSE3(xi), Matrix6d(adjoint(expSE3(xi)) * rightJacobianSE3(xi))), 1e-12);
  }
}

TEST(Se3, JacobiansMatchFiniteDifferences) {
  for (const Vector6d& xi : testTwists()) {
    const Eigen::Isometry3d X = expSE3(xi);
    // exp((xi + d)^) = exp((J_l d)^) exp(xi^) = exp(xi^) exp((J_r d)^)
    const Matrix6d left = numericJacobian([&](const Vector6d& d) { return logSE3(expSE3(xi + d) * X.inverse()); });
    const Matrix6d right = numericJacobian([&](const Vector6d& d) { return logSE3(X.inverse() * expSE3(xi + d)); });
    // log(exp(d^) X) = xi + J_l^-1 d, log(X exp(d^)) = xi + J_r^-1 d
    const Matrix6d left_inverse = numericJacobian([&](const Vector6d& d) { return logSE3(expSE3(d) * X); });
    const Matrix6d right_inverse = numericJacobian([&](const Vector6d& d) { return logSE3(X * expSE3(d)); });
    EXPECT_LT(relativeError(leftJacobianSE3(xi), left), 1e-6) << xi.transpose();
    EXPECT_LT(relativeError(rightJacobianSE3(xi), right), 1e-6) << xi.transpose();
    EXPECT_LT(relativeError(leftJacobianInverseSE3(xi), left_inverse), 1e-6) << xi.transpose();
    EXPECT_LT(relativeError(rightJacobianInverseSE3(xi), right_inverse), 1e-6) << xi.transpose();

    const Eigen::Vector3d theta = xi.tail<3>();
    const Eigen::Matrix3d R = expSO3(theta);
    const Eigen::Matrix3d so3_left =
        numericJacobian3([&](const Eigen::Vector3d& d) { return logSO3(expSO3(theta + d) * R.transpose()); });
    const Eigen::Matrix3d so3_right =
        numericJacobian3([&](const Eigen::Vector3d& d) { return logSO3(R.transpose() * expSO3(theta + d)); });
    const Eigen::Matrix3d so3_left_inverse =
        numericJacobian3([&](const Eigen::Vector3d& d) { return logSO3(expSO3(d) * R); });
    const Eigen::Matrix3d so3_right_inverse =
        numericJacobian3([&](const Eigen::Vector3d& d) { return logSO3(R * expSO3(d)); });
    EXPECT_LT(relativeError(leftJacobianSO3(theta), so3_left), 1e-6) << theta.transpose();
    EXPECT_LT(relativeError(rightJacobianSO3(theta), so3_right), 1e-6) << theta.transpose();
    EXPECT_LT(relativeError(leftJacobianInverseSO3(theta), so3_left_inverse), 1e-6) << theta.transpose();
    EXPECT_LT(relativeError(rightJacobianInverseSO3(theta), so3_right_inverse), 1e-6) << theta.transpose();
  }
}

TEST(Se3, AdjointMovesTwistsBetweenFrames) {
  for (const Vector6d& xi : testTwists()) {
    Vector6d eta;
    eta << 0.3, -0.2, 0.9, 0.4, 0.1, -0.6;
    const Eigen::Isometry3d X = expSE3(xi);
    EXPECT_LT((expSE3(adjoint(X) * eta).matrix() - (X * expSE3(eta) * X.inverse()).matrix()).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace se3
}  // namespace roam
