#ifndef ROAM_CONSENSUS_RIEMANNIAN_MANIFOLD_H
#define ROAM_CONSENSUS_RIEMANNIAN_MANIFOLD_H

namespace roam {

/// The manifold M of Problem 4 (Sec. 6.2) as distributed Riemannian optimisation
/// (Alg. 5) uses it: points x, tangent vectors v in T_x M (a vector space: Eigen
/// vectors, with + and scalar *), the exponential map, its inverse, the metric and the
/// squared distance d^2 of the aggregate distance phi (6.2).
///
/// consensusDirection(x, y) = -1/2 grad_x d^2(x, y) is what Alg. 5 line 4 sums over the
/// neighbours. For the geodesic distance of the metric it is Exp_x^-1(y) (the identity
/// below (6.3)), the default; a manifold whose d^2 is not that geodesic distance (the
/// Gamma-weighted pose distance of Sec. 6.5) overrides it.
template <class PointT, class TangentT>
class RiemannianManifold {
 public:
  using Point = PointT;
  using Tangent = TangentT;

  virtual ~RiemannianManifold() = default;

  /// The zero vector of T_x M.
  virtual Tangent zero(const Point& x) const = 0;
  /// Exp_x(v).
  virtual Point exp(const Point& x, const Tangent& v) const = 0;
  /// Exp_x^-1(y).
  virtual Tangent log(const Point& x, const Point& y) const = 0;
  /// <u, v>_x.
  virtual double inner(const Point& x, const Tangent& u, const Tangent& v) const = 0;

  /// d^2(x, y) of (6.2); the geodesic distance |Exp_x^-1(y)|_x squared by default.
  virtual double distanceSquared(const Point& x, const Point& y) const {
    const Tangent v = log(x, y);
    return inner(x, v, v);
  }
  /// -1/2 grad_x d^2(x, y); Exp_x^-1(y) by default.
  virtual Tangent consensusDirection(const Point& x, const Point& y) const { return log(x, y); }
};

}  // namespace roam

#endif
