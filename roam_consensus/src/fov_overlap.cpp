#include "roam_consensus/fov_overlap.h"

namespace roam {

double fovOverlap(const TeamPlan& plan, int self, double d_q, double gamma_q, std::vector<se3::Vector6d>* gradient) {
  const int T = plan.horizon();
  if (gradient) gradient->assign(plan.poses().size(), se3::Vector6d::Zero());
  const double reach = 2.0 * d_q;
  double f = 0.0;
  const auto pair = [&](int i_tau, int l, int l_tau) {
    const Eigen::Isometry3d& X = plan.pose(self, i_tau);
    const Eigen::Isometry3d& Y = plan.pose(l, l_tau);
    const Eigen::Vector3d d = X.translation() - Y.translation();
    const double distance = d.norm(), gap = reach - distance;
    if (gap <= 0.0) return;
    f -= gamma_q * gap * gap;
    if (!gradient || distance <= 0.0) return;  // coincident poses: no direction to part in
    // d f / d p_X = 2 gamma_q gap d / |d| (f rises as they part); d f / d p_Y = -that.
    const Eigen::Vector3d df_dp = 2.0 * gamma_q * gap / distance * d;
    (*gradient)[static_cast<size_t>(self) * T + i_tau].head<3>() += X.linear().transpose() * df_dp;
    (*gradient)[static_cast<size_t>(l) * T + l_tau].head<3>() -= Y.linear().transpose() * df_dp;
  };
  for (int tau = 0; tau < T; ++tau) {
    for (int tau2 = tau + 1; tau2 < T; ++tau2) pair(tau, self, tau2);
    for (int l = 0; l < plan.robots(); ++l)
      if (l != self)
        for (int tau2 = 0; tau2 < T; ++tau2) pair(tau, l, tau2);
  }
  return f;
}

}  // namespace roam
