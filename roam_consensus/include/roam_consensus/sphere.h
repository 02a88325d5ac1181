#ifndef ROAM_CONSENSUS_SPHERE_H
#define ROAM_CONSENSUS_SPHERE_H

#include <Eigen/Core>

#include "roam_consensus/riemannian_manifold.h"

namespace roam {

/// The unit sphere S^n in R^(n+1) with the metric of the ambient space (the S^1 of the
/// leading-eigenvector example (6.4), Fig. 6.2): tangent vectors at x are the ambient
/// vectors orthogonal to x, Exp is (6.5), Exp^-1 the great-circle arc of length
/// arccos(x^T y) towards y.
class Sphere final : public RiemannianManifold<Eigen::VectorXd, Eigen::VectorXd> {
 public:
  Tangent zero(const Point& x) const override { return Tangent::Zero(x.size()); }
  /// (6.5): cos|v| x + sin|v| v / |v|, renormalised against rounding.
  Point exp(const Point& x, const Tangent& v) const override;
  /// Undefined for antipodal points (every direction is a shortest path): returns 0.
  Tangent log(const Point& x, const Point& y) const override;
  double inner(const Point&, const Tangent& u, const Tangent& v) const override { return u.dot(v); }

  /// The tangent part (I - x x^T) g of an ambient vector: the Riemannian gradient of a
  /// function whose Euclidean gradient is g.
  static Tangent project(const Point& x, const Eigen::VectorXd& g) { return g - x.dot(g) * x; }
};

}  // namespace roam

#endif
