#include "ssmi_planner/viewpoint_objective.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace roam {

void ViewpointObjectiveOptions::validate() const {
  weights.validate();
  if (!(collision_weight >= 0.0) || !(overlap_weight >= 0.0) || !(fov_diameter >= 0.0))
    throw std::invalid_argument("ViewpointObjective: gamma_c, gamma_q and |F| must not be negative");
}

ViewpointObjective::ViewpointObjective(const ViewpointObjectiveOptions& options, const ViewpointGrid& viewpoints,
                                       ViewpointInformation& information, const FreeDistance& free_distance)
    : options_(options),
      viewpoints_(viewpoints),
      information_(information),
      weights_(options.weights),
      log_distance_(static_cast<size_t>(viewpoints.width()) * viewpoints.height(),
                    -std::numeric_limits<float>::infinity()) {
  options.validate();
  for (int y = 0; y < viewpoints.height(); ++y)
    for (int x = 0; x < viewpoints.width(); ++x)
      if (viewpoints.valid(x, y))
        log_distance_[static_cast<size_t>(y) * viewpoints.width() + x] =
            static_cast<float>(std::log(free_distance.at(x, y)));
}

TrajectoryEvaluation ViewpointObjective::evaluate(const std::vector<Eigen::Isometry3d>& poses, bool with_gradient) {
  TrajectoryEvaluation e;
  e.poses.resize(poses.size());
  const double gamma_c = options_.collision_weight;
  for (size_t i = 0; i < poses.size(); ++i) {
    PoseEvaluation& pe = e.poses[i];
    const std::vector<NeighbourViewpoint>& n = weights_.neighbourhood(poses[i], viewpoints_, with_gradient);
    pe.viewpoints = static_cast<int>(n.size());
    if (n.empty()) continue;
    // eta = sum w, beta = sum s w over the neighbourhood; the interpolated value is
    // beta / eta and its gradient (1 / eta^2) sum (eta s_V - beta) grad w_V (5.15).
    double eta = 0.0, information = 0.0, log_distance = 0.0;
    scores_.resize(n.size());
    for (size_t k = 0; k < n.size(); ++k) {
      const NeighbourViewpoint& v = n[k];
      const double I = information_.information(v.x, v.y, v.r);
      const double log_d = log_distance_[static_cast<size_t>(v.y) * viewpoints_.width() + v.x];
      scores_[k] = I + gamma_c * log_d;
      eta += v.weight;
      information += v.weight * I;
      log_distance += v.weight * log_d;
    }
    const double beta = information + gamma_c * log_distance;
    pe.information = information / eta;
    pe.log_free_distance = log_distance / eta;
    if (with_gradient) {
      for (size_t k = 0; k < n.size(); ++k) pe.gradient += (eta * scores_[k] - beta) * n[k].gradient;
      pe.gradient /= eta * eta;
    }
    e.information += pe.information;
    e.collision += gamma_c * pe.log_free_distance;
  }
  // The FoV-overlap penalty (5.11): each pair counted twice with gamma_q / 2 in (5.12),
  // i.e. once with gamma_q. d q / d p_i = -2 max(0, 2 delta_q - |p_i - p_j|) u_ij, and
  // p moves by R rho under X exp(psi^).
  const double reach = 2.0 * overlapRadius(), gamma_q = options_.overlap_weight;
  for (size_t i = 0; i < poses.size(); ++i)
    for (size_t j = i + 1; j < poses.size(); ++j) {
      const Eigen::Vector3d d = poses[i].translation() - poses[j].translation();
      const double distance = d.norm(), gap = reach - distance;
      if (gap <= 0.0) continue;
      e.overlap += gamma_q * gap * gap;
      if (with_gradient && distance > 0.0) {
        const Eigen::Vector3d dq_dpi = -2.0 * gap * d / distance;
        e.poses[i].gradient.head<3>() -= gamma_q * poses[i].linear().transpose() * dq_dpi;
        e.poses[j].gradient.head<3>() += gamma_q * poses[j].linear().transpose() * dq_dpi;
      }
    }
  e.value = e.information + e.collision - e.overlap;
  return e;
}

}  // namespace roam
