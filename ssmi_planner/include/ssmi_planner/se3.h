#ifndef SSMI_PLANNER_SE3_H
#define SSMI_PLANNER_SE3_H

#include <Eigen/Geometry>

// The matrix Lie groups SO(3) and SE(3) of Sec. 2.4 (and Barfoot, "State Estimation
// for Robotics", Ch. 7, whose formulas they follow).
//
// Conventions, used everywhere in ROAM:
// - A twist is xi = [rho; theta] in R^6, TRANSLATION FIRST (Sec. 2.4):
//   xi^ = [theta^ rho; 0 0], exp(xi^) = [exp(theta^), J_l(theta) rho; 0, 1].
//   A weight matrix on twists is therefore diag(translation x, y, z, rotation x, y, z):
//   DESIGN's Gamma = diag(1, 1, 1, 0.1, 0.1, 0.1).
// - Left Jacobian J_l: exp((xi + d)^) ~= exp((J_l(xi) d)^) exp(xi^); right Jacobian
//   J_r: exp((xi + d)^) ~= exp(xi^) exp((J_r(xi) d)^); J_r(xi) = J_l(-xi).
//   Hence log(exp(d^) exp(xi^)) ~= xi + J_l^-1(xi) d and
//   log(exp(xi^) exp(d^)) ~= xi + J_r^-1(xi) d for small d.
// - log returns rotation angles in [0, pi]. Every function is exact to rounding near
//   theta = 0 (Taylor series below 0.1 rad) and near theta = pi (the rotation axis of
//   log from the symmetric part of R); J_l^-1 is finite up to pi (singular at 2 pi).

namespace roam {
namespace se3 {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// theta^: the skew-symmetric matrix with theta^ v = theta x v.
Eigen::Matrix3d hat(const Eigen::Vector3d& theta);
/// The inverse of hat() (the skew part of `m`).
Eigen::Vector3d vee(const Eigen::Matrix3d& m);
/// xi^ in se(3), a 4x4 matrix.
Eigen::Matrix4d hat(const Vector6d& xi);
/// The inverse of hat(Vector6d).
Vector6d vee(const Eigen::Matrix4d& m);

/// Rodrigues' formula (Sec. 2.4).
Eigen::Matrix3d expSO3(const Eigen::Vector3d& theta);
/// The rotation vector of R, |theta| in [0, pi].
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);
Eigen::Isometry3d expSE3(const Vector6d& xi);
/// [rho; theta] with theta = log(R), rho = J_l^-1(theta) p (Sec. 2.4).
Vector6d logSE3(const Eigen::Isometry3d& X);

/// SO(3) Jacobians (Sec. 2.4) and their inverses.
Eigen::Matrix3d leftJacobianSO3(const Eigen::Vector3d& theta);
Eigen::Matrix3d rightJacobianSO3(const Eigen::Vector3d& theta);
Eigen::Matrix3d leftJacobianInverseSO3(const Eigen::Vector3d& theta);
Eigen::Matrix3d rightJacobianInverseSO3(const Eigen::Vector3d& theta);

/// Q_l(rho, theta) of the SE(3) Jacobians (Sec. 2.4's double series), in Barfoot's
/// closed form (7.86b). One theta, many rho: the coefficients depend on theta only, so
/// a caller that evaluates Q for many translations with one rotation keeps this object.
class LeftJacobianQ {
 public:
  explicit LeftJacobianQ(const Eigen::Vector3d& theta);
  Eigen::Matrix3d operator()(const Eigen::Vector3d& rho) const;
  /// Q_l(rho, theta)^T u without forming the matrix (cross products only).
  Eigen::Vector3d transposeTimes(const Eigen::Vector3d& rho, const Eigen::Vector3d& u) const;

 private:
  Eigen::Vector3d theta_;
  double a1_, a2_, a3_;  ///< coefficients of the three groups of products in (7.86b)
};

/// SE(3) Jacobians [J, Q; 0, J] (Sec. 2.4), Q_r(xi) = Q_l(-xi), and their inverses
/// [J^-1, -J^-1 Q J^-1; 0, J^-1].
Matrix6d leftJacobianSE3(const Vector6d& xi);
Matrix6d rightJacobianSE3(const Vector6d& xi);
Matrix6d leftJacobianInverseSE3(const Vector6d& xi);
Matrix6d rightJacobianInverseSE3(const Vector6d& xi);

/// Ad(X) = [R, p^ R; 0, R]: X exp(xi^) X^-1 = exp((Ad(X) xi)^).
Matrix6d adjoint(const Eigen::Isometry3d& X);

}  // namespace se3
}  // namespace roam

#endif
