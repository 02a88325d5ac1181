#include "roam_consensus/sphere.h"

#include <algorithm>
#include <cmath>

namespace roam {

Sphere::Point Sphere::exp(const Point& x, const Tangent& v) const {
  const double n = v.norm();
  if (n < 1e-12) return x;
  const Point y = std::cos(n) * x + (std::sin(n) / n) * v;
  return y / y.norm();
}

Sphere::Tangent Sphere::log(const Point& x, const Point& y) const {
  const double c = std::clamp(x.dot(y), -1.0, 1.0);
  const Tangent u = y - c * x;  // the direction of y in T_x, of length sin(theta)
  const double s = u.norm();
  if (s < 1e-12) return zero(x);
  return (std::atan2(s, c) / s) * u;  // atan2: accurate for nearby points, unlike acos(c)
}

}  // namespace roam
