#include "ssmi_planner/viewpoint_weights.h"

#include <cmath>
#include <stdexcept>

namespace roam {

void ViewpointWeightOptions::validate() const {
  if (!(xi_max > 0.0) || !std::isfinite(xi_max)) throw std::invalid_argument("ViewpointWeights: xi_max must be positive");
  if (!(gamma.minCoeff() > 0.0) || !gamma.allFinite())
    throw std::invalid_argument("ViewpointWeights: Gamma must be positive");
  if (stride < 1) throw std::invalid_argument("ViewpointWeights: stride must be at least 1");
}

namespace {

/// The first index >= `from` whose world index (world0 + index) is a multiple of `stride`.
int firstOnStride(int64_t world0, int from, int stride) {
  const int64_t remainder = ((world0 + from) % stride + stride) % stride;
  return remainder == 0 ? from : from + static_cast<int>(stride - remainder);
}

}  // namespace

ViewpointWeights::ViewpointWeights(const ViewpointWeightOptions& options) : options_(options) { options.validate(); }

double ViewpointWeights::distance(const Eigen::Isometry3d& X, const Eigen::Isometry3d& V) const {
  const se3::Vector6d xi = se3::logSE3(X.inverse() * V);
  return M_PI / options_.xi_max * std::sqrt(xi.dot(options_.gamma.cwiseProduct(xi)));
}

const std::vector<NeighbourViewpoint>& ViewpointWeights::neighbourhood(const Eigen::Isometry3d& X,
                                                                       const ViewpointGrid& grid,
                                                                       bool with_gradient) {
  neighbours_.clear();
  const double c = M_PI / options_.xi_max, limit = options_.xi_max * options_.xi_max;
  const Eigen::Vector3d gamma_rho = options_.gamma.head<3>(), gamma_theta = options_.gamma.tail<3>();
  const Eigen::Matrix3d Rt = X.linear().transpose();
  const Eigen::Vector3d p = X.translation();

  // xi_XV = [J_l^-1(theta) t; theta] with theta = log(R_X^T R_V), t = R_X^T (v - p):
  // everything that depends on the orientation only is computed once per orientation.
  // At |theta| = pi (a viewpoint facing exactly away, common when paths run along the
  // grid) log has two values, +-theta, and delta a kink: the gradient there is the
  // mean of both branches, the one central differences see.
  struct Branch {
    Eigen::Vector3d gamma_theta;  ///< Gamma_theta theta
    Eigen::Matrix3d inverse;      ///< J_l^-1(theta)
    se3::LeftJacobianQ Q;
  };
  struct Orientation {
    int r;
    double theta_term;  ///< theta^T Gamma_theta theta, the same for both branches
    int branches;
    Branch branch[2];
  };
  auto branchOf = [&](const Eigen::Vector3d& theta) {
    return Branch{gamma_theta.cwiseProduct(theta), se3::leftJacobianInverseSO3(theta), se3::LeftJacobianQ(theta)};
  };
  thread_local std::vector<Orientation> orientations;
  orientations.clear();
  double smallest_theta_term = limit;
  for (int r = 0; r < grid.numOrientations(); ++r) {
    const Eigen::Vector3d theta = se3::logSO3(Rt * grid.rotation(r));
    const double term = theta.dot(gamma_theta.cwiseProduct(theta));
    if (term > limit) continue;
    const bool at_pi = M_PI - theta.norm() < 1e-9;
    orientations.push_back({r, term, at_pi ? 2 : 1, {branchOf(theta), branchOf(at_pi ? -theta : theta)}});
    smallest_theta_term = std::min(smallest_theta_term, term);
  }
  if (orientations.empty()) return neighbours_;

  // grad w = c^2 (sin delta / delta) J_l^-T(xi) Gamma xi, with
  // J_l^-1 = [J^-1, -J^-1 Q J^-1; 0, J^-1] transposed onto [Gamma rho; Gamma theta].
  auto gradientOf = [&](const Branch& b, const Eigen::Vector3d& rho) {
    const Eigen::Vector3d u = b.inverse.transpose() * gamma_rho.cwiseProduct(rho);
    const Eigen::Vector3d v = b.inverse.transpose() * (b.gamma_theta - b.Q.transposeTimes(rho, u));
    se3::Vector6d g;
    g << u, v;
    return g;
  };

  // |t| = |J_l(theta) rho| <= |rho| (J_l averages rotations), and
  // rho^T Gamma_rho rho <= xi_max^2 - theta^T Gamma_theta theta bounds |rho|.
  const double reach = std::sqrt((limit - smallest_theta_term) / gamma_rho.minCoeff());
  int cx, cy;
  grid.cellOf(p.x(), p.y(), cx, cy);
  const int cells = static_cast<int>(std::ceil(reach / grid.resolution())) + 1;
  const int stride = options_.stride;
  for (int y = firstOnStride(grid.worldY(0), cy - cells, stride); y <= cy + cells; y += stride)
    for (int x = firstOnStride(grid.worldX(0), cx - cells, stride); x <= cx + cells; x += stride) {
      if (!grid.valid(x, y)) continue;
      const Eigen::Vector3d t = Rt * (grid.position(x, y) - p);
      if (t.squaredNorm() > reach * reach) continue;
      for (const Orientation& o : orientations) {
        const Eigen::Vector3d rho = o.branch[0].inverse * t;
        const double squared = rho.dot(gamma_rho.cwiseProduct(rho)) + o.theta_term;
        if (squared > limit) continue;  // delta > pi: upsilon = 0
        const double delta = c * std::sqrt(squared);
        NeighbourViewpoint n{x, y, o.r, 1.0 + std::cos(delta), se3::Vector6d::Zero()};
        if (with_gradient) {
          const double sinc = delta < 1e-4 ? 1.0 - delta * delta / 6.0 : std::sin(delta) / delta;
          n.gradient = gradientOf(o.branch[0], rho);
          if (o.branches == 2) n.gradient = 0.5 * (n.gradient + gradientOf(o.branch[1], o.branch[1].inverse * t));
          n.gradient *= c * c * sinc;
        }
        neighbours_.push_back(n);
      }
    }
  return neighbours_;
}

std::vector<WeightedViewpoint> ViewpointWeights::weights(const Eigen::Isometry3d& X, const ViewpointGrid& grid) {
  const std::vector<NeighbourViewpoint>& n = neighbourhood(X, grid, true);
  double eta = 0.0;
  se3::Vector6d eta_gradient = se3::Vector6d::Zero();
  for (const NeighbourViewpoint& v : n) {
    eta += v.weight;
    eta_gradient += v.gradient;
  }
  std::vector<WeightedViewpoint> out;
  out.reserve(n.size());
  for (const NeighbourViewpoint& v : n)
    out.push_back({v.x, v.y, v.r, v.weight / eta, (v.gradient * eta - v.weight * eta_gradient) / (eta * eta)});
  return out;
}

}  // namespace roam
