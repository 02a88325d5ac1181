#include "ssmi_planner/se3.h"

#include <algorithm>
#include <cmath>

namespace roam {
namespace se3 {
namespace {

// Below this angle the coefficients come from their Taylor series (to phi^6): the
// closed forms lose up to half the digits to cancellation there (the numerator of a3
// is ~phi^5 / 60), the series' next terms are below 1e-13 relative.
constexpr double kSmallAngle = 0.1;

/// sin(phi) / phi
double sinc(double phi) {
  const double p2 = phi * phi;
  return phi < kSmallAngle ? 1.0 - p2 / 6.0 * (1.0 - p2 / 20.0 * (1.0 - p2 / 42.0)) : std::sin(phi) / phi;
}
/// (1 - cos(phi)) / phi^2
double oneMinusCosOverSquare(double phi) {
  const double p2 = phi * phi;
  return phi < kSmallAngle ? 0.5 - p2 / 24.0 * (1.0 - p2 / 30.0 * (1.0 - p2 / 56.0)) : (1.0 - std::cos(phi)) / p2;
}
/// (phi - sin(phi)) / phi^3
double phiMinusSinOverCube(double phi) {
  const double p2 = phi * phi;
  return phi < kSmallAngle ? 1.0 / 6.0 - p2 / 120.0 * (1.0 - p2 / 42.0 * (1.0 - p2 / 72.0))
                           : (phi - std::sin(phi)) / (p2 * phi);
}
/// (1 - (phi / 2) cot(phi / 2)) / phi^2, the theta^2 coefficient of J_l^-1; finite
/// up to phi = pi (cot(pi / 2) = 0) and beyond, singular at 2 pi.
double inverseJacobianCoefficient(double phi) {
  const double p2 = phi * phi;
  if (phi < kSmallAngle) return 1.0 / 12.0 + p2 / 720.0 + p2 * p2 / 30240.0 + p2 * p2 * p2 / 1209600.0;
  const double half = 0.5 * phi;
  return (1.0 - half * std::cos(half) / std::sin(half)) / p2;
}

Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& theta) {
  const double phi = theta.norm();
  const Eigen::Matrix3d t = hat(theta);
  return Eigen::Matrix3d::Identity() + oneMinusCosOverSquare(phi) * t + phiMinusSinOverCube(phi) * t * t;
}

Eigen::Matrix3d leftJacobianInverse(const Eigen::Vector3d& theta) {
  const Eigen::Matrix3d t = hat(theta);
  return Eigen::Matrix3d::Identity() - 0.5 * t + inverseJacobianCoefficient(theta.norm()) * t * t;
}

/// [J, Q; 0, J] and its inverse for the left Jacobian at xi; the right ones are the
/// left ones at -xi.
Matrix6d leftSE3(const Vector6d& xi) {
  const Eigen::Vector3d rho = xi.head<3>(), theta = xi.tail<3>();
  Matrix6d J = Matrix6d::Zero();
  J.topLeftCorner<3, 3>() = J.bottomRightCorner<3, 3>() = leftJacobian(theta);
  J.topRightCorner<3, 3>() = LeftJacobianQ(theta)(rho);
  return J;
}

Matrix6d leftInverseSE3(const Vector6d& xi) {
  const Eigen::Vector3d rho = xi.head<3>(), theta = xi.tail<3>();
  const Eigen::Matrix3d inverse = leftJacobianInverse(theta);
  Matrix6d J = Matrix6d::Zero();
  J.topLeftCorner<3, 3>() = J.bottomRightCorner<3, 3>() = inverse;
  J.topRightCorner<3, 3>() = -inverse * LeftJacobianQ(theta)(rho) * inverse;
  return J;
}

}  // namespace

Eigen::Matrix3d hat(const Eigen::Vector3d& t) {
  Eigen::Matrix3d m;
  m << 0.0, -t.z(), t.y(), t.z(), 0.0, -t.x(), -t.y(), t.x(), 0.0;
  return m;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

Eigen::Matrix4d hat(const Vector6d& xi) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.topLeftCorner<3, 3>() = hat(Eigen::Vector3d(xi.tail<3>()));
  m.topRightCorner<3, 1>() = xi.head<3>();
  return m;
}

Vector6d vee(const Eigen::Matrix4d& m) {
  Vector6d xi;
  xi << m.topRightCorner<3, 1>(), vee(Eigen::Matrix3d(m.topLeftCorner<3, 3>()));
  return xi;
}

Eigen::Matrix3d expSO3(const Eigen::Vector3d& theta) {
  const double phi = theta.norm();
  const Eigen::Matrix3d t = hat(theta);
  return Eigen::Matrix3d::Identity() + sinc(phi) * t + oneMinusCosOverSquare(phi) * t * t;
}

Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
  const double c = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  // R - R^T = 2 sin(phi) a^: its vee gives sin(phi) a, accurate unless phi ~ pi.
  const Eigen::Vector3d w = vee(R);
  const double s = w.norm();
  const double phi = std::atan2(s, c);
  if (c > -0.999) return s > 0.0 ? Eigen::Vector3d(phi / s * w) : Eigen::Vector3d::Zero();
  // Near pi sin(phi) vanishes; the axis comes from the symmetric part
  // (R + R^T) / 2 - cos(phi) I = (1 - cos(phi)) a a^T, its largest column, and the
  // sign from the skew part (both signs are valid at pi exactly).
  const Eigen::Matrix3d M = 0.5 * (R + R.transpose()) - c * Eigen::Matrix3d::Identity();
  int k;
  M.diagonal().maxCoeff(&k);
  Eigen::Vector3d a = M.col(k) / std::sqrt(M(k, k) * (1.0 - c));
  if (a.dot(w) < 0.0) a = -a;
  return phi * a.normalized();
}

Eigen::Isometry3d expSE3(const Vector6d& xi) {
  const Eigen::Vector3d theta = xi.tail<3>();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = expSO3(theta);
  X.translation() = leftJacobian(theta) * xi.head<3>();
  return X;
}

Vector6d logSE3(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d theta = logSO3(X.linear());
  Vector6d xi;
  xi << leftJacobianInverse(theta) * X.translation(), theta;
  return xi;
}

Eigen::Matrix3d leftJacobianSO3(const Eigen::Vector3d& theta) { return leftJacobian(theta); }
Eigen::Matrix3d rightJacobianSO3(const Eigen::Vector3d& theta) { return leftJacobian(-theta); }
Eigen::Matrix3d leftJacobianInverseSO3(const Eigen::Vector3d& theta) { return leftJacobianInverse(theta); }
Eigen::Matrix3d rightJacobianInverseSO3(const Eigen::Vector3d& theta) { return leftJacobianInverse(-theta); }

LeftJacobianQ::LeftJacobianQ(const Eigen::Vector3d& theta) : theta_(theta) {
  const double phi = theta.norm(), p2 = phi * phi;
  a1_ = phiMinusSinOverCube(phi);
  if (phi < kSmallAngle) {
    a2_ = 1.0 / 24.0 - p2 / 720.0 + p2 * p2 / 40320.0 - p2 * p2 * p2 / 3628800.0;
    a3_ = 1.0 / 120.0 - p2 / 2520.0 + p2 * p2 / 120960.0 - p2 * p2 * p2 / 9979200.0;
  } else {
    a2_ = (p2 + 2.0 * std::cos(phi) - 2.0) / (2.0 * p2 * p2);
    a3_ = (2.0 * phi - 3.0 * std::sin(phi) + phi * std::cos(phi)) / (2.0 * p2 * p2 * phi);
  }
}

Eigen::Matrix3d LeftJacobianQ::operator()(const Eigen::Vector3d& rho) const {
  const Eigen::Matrix3d t = hat(theta_), r = hat(rho);
  const Eigen::Matrix3d tr = t * r, rt = r * t, trt = tr * t;
  return 0.5 * r + a1_ * (tr + rt + trt) + a2_ * (t * tr + rt * t - 3.0 * trt) + a3_ * (trt * t + t * trt);
}

Eigen::Vector3d LeftJacobianQ::transposeTimes(const Eigen::Vector3d& rho, const Eigen::Vector3d& u) const {
  // The transpose of a product of n skew matrices is (-1)^n times the reversed
  // product, so every term of (7.86b) becomes nested cross products with u.
  const Eigen::Vector3d& t = theta_;
  const Eigen::Vector3d tu = t.cross(u), ru = rho.cross(u), rtu = rho.cross(tu), ttu = t.cross(tu);
  const Eigen::Vector3d trtu = t.cross(rtu), tru = t.cross(ru);
  return -0.5 * ru + a1_ * (rtu + tru - trtu) + a2_ * (-rho.cross(ttu) - t.cross(tru) + 3.0 * trtu) +
         a3_ * (t.cross(trtu) + t.cross(rho.cross(ttu)));
}

Matrix6d leftJacobianSE3(const Vector6d& xi) { return leftSE3(xi); }
Matrix6d rightJacobianSE3(const Vector6d& xi) { return leftSE3(-xi); }
Matrix6d leftJacobianInverseSE3(const Vector6d& xi) { return leftInverseSE3(xi); }
Matrix6d rightJacobianInverseSE3(const Vector6d& xi) { return leftInverseSE3(-xi); }

Matrix6d adjoint(const Eigen::Isometry3d& X) {
  Matrix6d A = Matrix6d::Zero();
  A.topLeftCorner<3, 3>() = A.bottomRightCorner<3, 3>() = X.linear();
  A.topRightCorner<3, 3>() = hat(Eigen::Vector3d(X.translation())) * X.linear();
  return A;
}

}  // namespace se3
}  // namespace roam
