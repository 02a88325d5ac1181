#include "roam_consensus/team_plan_consensus.h"

#include <cmath>
#include <stdexcept>

#include "roam_consensus/distributed_optimizer.h"
#include "roam_consensus/fov_overlap.h"

namespace roam {

void TeamPlanOptions::validate() const {
  if (!(consensus_step >= 0.0 && consensus_step <= 1.0))
    throw std::invalid_argument("TeamPlanOptions: consensus_step (eps_p) must be in [0, 1]");
  if (!(gradient_step >= 0.0) || !(overlap_weight >= 0.0) || !(overlap_distance >= 0.0) || iterations < 0 ||
      !(max_step > 0.0))
    throw std::invalid_argument(
        "TeamPlanOptions: gradient_step, overlap_weight, overlap_distance and iterations must not be negative, "
        "max_step must be positive");
  if (!(gamma.minCoeff() > 0.0) || !gamma.allFinite())
    throw std::invalid_argument("TeamPlanOptions: Gamma must be positive");
}

TeamPlanConsensus::TeamPlanConsensus(const TeamPlanOptions& options, const CommunicationGraph& graph, int self,
                                     int horizon)
    : options_(options), graph_(graph), self_(self), horizon_(horizon), manifold_(options.gamma) {
  options.validate();
  if (self < 0 || self >= graph.size()) throw std::invalid_argument("TeamPlanConsensus: robot outside the team");
  if (horizon < 1) throw std::invalid_argument("TeamPlanConsensus: the horizon T must be at least 1");
}

void TeamPlanConsensus::start(uint64_t round, const TeamPlan& initial) {
  if (initial.robots() != graph_.size() || initial.horizon() != horizon_)
    throw std::invalid_argument("TeamPlanConsensus::start: the plan must hold |V| x T poses");
  plan_ = initial;
  round_ = round;
  started_ = true;
  iteration_ = 0;
  buffer_.clear();
}

bool TeamPlanConsensus::receive(int neighbour, uint64_t round, const TeamPlan& plan) {
  if (!started_ || round != round_ || neighbour == self_ || neighbour < 0 || neighbour >= graph_.size() ||
      !graph_.adjacent(self_, neighbour) || !plan.sameShape(plan_))
    return false;
  buffer_[neighbour] = plan;
  return true;
}

PlanIteration TeamPlanConsensus::iterate(const TrajectoryGradient& own_objective) {
  if (finished()) throw std::logic_error("TeamPlanConsensus::iterate: no planning round is running");
  PlanIteration result;
  result.iteration = iteration_;

  // Line 5: the consensus step on SE(3)^{|V| T} with the buffered plans.
  std::vector<WeightedNeighbour<std::vector<Eigen::Isometry3d>>> neighbours;
  for (const auto& [robot, plan] : buffer_) {
    const double a = graph_.weight(self_, robot);
    neighbours.push_back({a, &plan.poses()});
    result.disagreement += a * manifold_.distanceSquared(plan_.poses(), plan.poses());
  }
  result.neighbours = static_cast<int>(neighbours.size());
  TeamPlan mixed = plan_;
  if (!neighbours.empty()) mixed.poses() = consensusStep(manifold_, plan_.poses(), neighbours, options_.consensus_step);
  buffer_.clear();

  // Lines 7-16: f for the own trajectory, FoV overlap (6.16) for every pose.
  std::vector<se3::Vector6d> g;
  result.overlap = fovOverlap(mixed, self_, options_.overlap_distance, options_.overlap_weight, &g);
  const std::vector<se3::Vector6d> own = own_objective(mixed.trajectory(self_));
  if (static_cast<int>(own.size()) != horizon_)
    throw std::invalid_argument("TeamPlanConsensus::iterate: the objective must give one gradient per pose");
  for (int tau = 0; tau < horizon_; ++tau) g[static_cast<size_t>(self_) * horizon_ + tau] += own[tau];

  // Line 19: X = X~ exp(alpha_p^(k) g^), each pose's step capped at max_step.
  const double alpha = options_.gradient_step / (iteration_ + 1);
  Eigen::VectorXd step(6 * g.size());
  for (size_t k = 0; k < g.size(); ++k) {
    se3::Vector6d s = alpha * g[k];
    const double length = std::sqrt(s.dot(options_.gamma.cwiseProduct(s)));
    if (length > options_.max_step) s *= options_.max_step / length;
    step.segment<6>(6 * k) = s;
  }
  plan_.poses() = manifold_.exp(mixed.poses(), step);
  ++iteration_;
  return result;
}

}  // namespace roam
