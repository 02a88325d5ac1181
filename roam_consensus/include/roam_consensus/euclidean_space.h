#ifndef ROAM_CONSENSUS_EUCLIDEAN_SPACE_H
#define ROAM_CONSENSUS_EUCLIDEAN_SPACE_H

#include <Eigen/Core>

#include "roam_consensus/riemannian_manifold.h"

namespace roam {

/// R^n: Exp_x(v) = x + v, Exp_x^-1(y) = y - x, the dot product. The log-odds of a map
/// cell live here (Problem 5), which makes Alg. 6 line 4 the difference form
/// h_i + eps sum_j A_ij (h_j - h_i).
class EuclideanSpace final : public RiemannianManifold<Eigen::VectorXd, Eigen::VectorXd> {
 public:
  Tangent zero(const Point& x) const override { return Tangent::Zero(x.size()); }
  Point exp(const Point& x, const Tangent& v) const override { return x + v; }
  Tangent log(const Point& x, const Point& y) const override { return y - x; }
  double inner(const Point&, const Tangent& u, const Tangent& v) const override { return u.dot(v); }
};

}  // namespace roam

#endif
