#include "roam_consensus/se3_product.h"

#include <stdexcept>

namespace roam {
namespace {

void checkSizes(const Se3Product::Point& x, const Se3Product::Point& y) {
  if (x.size() != y.size()) throw std::invalid_argument("Se3Product: plans of different lengths");
}

}  // namespace

se3::Vector6d poseConsensusDirection(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y,
                                     const se3::Vector6d& gamma) {
  const se3::Vector6d xi = se3::logSE3(X.inverse() * Y);
  return se3::leftJacobianInverseSE3(xi).transpose() * gamma.cwiseProduct(xi);
}

double poseDistanceSquared(const Eigen::Isometry3d& X, const Eigen::Isometry3d& Y, const se3::Vector6d& gamma) {
  const se3::Vector6d xi = se3::logSE3(X.inverse() * Y);
  return xi.dot(gamma.cwiseProduct(xi));
}

Se3Product::Point Se3Product::exp(const Point& x, const Tangent& v) const {
  if (v.size() != 6 * static_cast<Eigen::Index>(x.size())) throw std::invalid_argument("Se3Product: twist size");
  Point y(x.size());
  for (size_t k = 0; k < x.size(); ++k) y[k] = x[k] * se3::expSE3(v.segment<6>(6 * k));
  return y;
}

Se3Product::Tangent Se3Product::log(const Point& x, const Point& y) const {
  checkSizes(x, y);
  Tangent v(6 * x.size());
  for (size_t k = 0; k < x.size(); ++k) v.segment<6>(6 * k) = se3::logSE3(x[k].inverse() * y[k]);
  return v;
}

double Se3Product::distanceSquared(const Point& x, const Point& y) const {
  checkSizes(x, y);
  double sum = 0.0;
  for (size_t k = 0; k < x.size(); ++k) sum += poseDistanceSquared(x[k], y[k], gamma_);
  return sum;
}

Se3Product::Tangent Se3Product::consensusDirection(const Point& x, const Point& y) const {
  checkSizes(x, y);
  Tangent v(6 * x.size());
  for (size_t k = 0; k < x.size(); ++k) v.segment<6>(6 * k) = poseConsensusDirection(x[k], y[k], gamma_);
  return v;
}

}  // namespace roam
