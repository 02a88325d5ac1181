#ifndef ROAM_CONSENSUS_SE3_PRODUCT_H
#define ROAM_CONSENSUS_SE3_PRODUCT_H

#include <Eigen/Geometry>

#include <vector>

#include "roam_consensus/riemannian_manifold.h"
#include "ssmi_planner/se3.h"

namespace roam {

/// -1/2 of the robot-frame gradient of the pose distance of Sec. 6.5,
/// d^2(X, Y) = xi^T Gamma xi with xi = log(X^-1 Y)^v, for X exp(psi^):
/// log(exp(-psi^) X^-1 Y) = xi - J_l^-1(xi) psi + O(psi^2) (se3.h), hence
/// -1/2 grad d^2 = J_l^-T(xi) Gamma xi, the summand of Alg. 7 line 5.
se3::Vector6d poseConsensusDirection(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y,
                                     const se3::Vector6d& gamma);

/// d^2(X, Y) = xi^T Gamma xi of Sec. 6.5.
double poseDistanceSquared(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y, const se3::Vector6d& gamma);

/// SE(3)^n, the space of team plans (Sec. 6.5: n = |V| T poses). A tangent vector
/// stacks one robot-frame twist [rho; theta] per pose (6n values); Exp applies each
/// as a right perturbation X exp(v^) (Alg. 7 line 19), Exp^-1 is log(X^-1 Y)^v per
/// pose, the metric is the dot product of the twists (the one Alg. 7 writes its
/// gradients in), and d^2 is (6.17): the sum of the Gamma-weighted pose distances.
/// That d^2 is not the geodesic distance of the metric, so the consensus direction is
/// its own gradient, J_l^-T(xi) Gamma xi per pose (Alg. 7 line 5), not Exp^-1.
class Se3Product final : public RiemannianManifold<std::vector<Eigen::Isometry3d>, Eigen::VectorXd> {
 public:
  explicit Se3Product(const se3::Vector6d& gamma = (se3::Vector6d() << 1, 1, 1, 0.1, 0.1, 0.1).finished())
      : gamma_(gamma) {}

  const se3::Vector6d& gamma() const { return gamma_; }

  Tangent zero(const Point& x) const override { return Tangent::Zero(6 * static_cast<Eigen::Index>(x.size())); }
  Point exp(const Point& x, const Tangent& v) const override;
  Tangent log(const Point& x, const Point& y) const override;
  double inner(const Point&, const Tangent& u, const Tangent& v) const override { return u.dot(v); }
  double distanceSquared(const Point& x, const Point& y) const override;
  Tangent consensusDirection(const Point& x, const Point& y) const override;

 private:
  se3::Vector6d gamma_;
};

}  // namespace roam

#endif
