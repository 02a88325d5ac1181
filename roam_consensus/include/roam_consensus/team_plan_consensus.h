#ifndef ROAM_CONSENSUS_TEAM_PLAN_CONSENSUS_H
#define ROAM_CONSENSUS_TEAM_PLAN_CONSENSUS_H

#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "roam_consensus/communication_graph.h"
#include "roam_consensus/se3_product.h"
#include "roam_consensus/team_plan.h"

namespace roam {

/// Alg. 7 and Table 6.1. Sec. 6.6.2's modes: `egocentric` is consensus_step =
/// overlap_weight = 0, `frontier` is iterations = 0 (the initial plan is executed).
struct TeamPlanOptions {
  double consensus_step = 0.1;     ///< eps_p of line 5
  double gradient_step = 0.1;      ///< alpha_p^(k) = gradient_step / (k + 1) of line 19
  double overlap_weight = 1e-2;    ///< gamma_q of (6.16)
  double overlap_distance = 20.0;  ///< d_q = |F| + xi_max [m] of q
  /// Gamma of the pose distance (Sec. 6.5), translation first (se3.h).
  se3::Vector6d gamma = (se3::Vector6d() << 1.0, 1.0, 1.0, 0.1, 0.1, 0.1).finished();
  int iterations = 20;  ///< k_p
  /// [m, metric of Gamma] The longest gradient step of one pose per iteration. Not in
  /// the dissertation: alpha_p times a gradient in nats per metre can throw a pose far
  /// beyond the xi_max neighbourhood its gradient describes (as Alg. 4's max_step).
  double max_step = 1.0;

  /// Throws std::invalid_argument for negative values, consensus_step > 1 or
  /// Gamma not positive.
  void validate() const;
};

/// The gradient of f (Sec. 6.5, collision and information) with respect to each pose
/// of robot i's own trajectory, in the robot frame [rho; theta] (Alg. 7 lines 8-10):
/// viewpointGradient() adapts the viewpoint objective of Ch. 5.
using TrajectoryGradient = std::function<std::vector<se3::Vector6d>(const std::vector<Eigen::Isometry3d>&)>;

struct PlanIteration {
  int iteration = 0;           ///< k of this iteration (0-based)
  int neighbours = 0;          ///< neighbour plans used by its consensus step
  double disagreement = 0.0;   ///< sum_j A_ij d^2(X^i, X^j) (6.17) over those, before the step
  double overlap = 0.0;        ///< the overlap part of f^i (6.16) at the consensus point
};

/// Alg. 7 at robot i for one planning round: the robot holds a plan X^i for the whole
/// team and, every iteration, (line 5) moves each pose towards its neighbours' plans of
/// that pose, X~ = X exp(eps_p sum_j A_ij (J_l^-T(xi) Gamma xi)^) with xi = log(X^-1 X^j)
/// (Alg. 5's consensus step on Se3Product), (lines 7-16) takes the gradient of its
/// local objective (6.16) -- f for its own trajectory, FoV overlap for every pose --
/// and (line 19) applies it, X = X~ exp(alpha_p^(k) g^). Plans from the neighbours are
/// buffered between iterations (latest per neighbour) and the buffer is cleared by each
/// iteration (Sec. 6.6.1); nothing waits for a neighbour, so a silent one only drops
/// out of the consensus step. After k_p iterations the robot executes its own row.
class TeamPlanConsensus {
 public:
  /// Throws std::invalid_argument for bad options, a robot outside the graph or a
  /// horizon below 1.
  TeamPlanConsensus(const TeamPlanOptions& options, const CommunicationGraph& graph, int self, int horizon);

  const TeamPlanOptions& options() const { return options_; }

  /// Line 1: a new round from the initial plan (frontierTeamPlan); k = 0, buffer
  /// cleared. Throws std::invalid_argument for a plan not of |V| x T poses.
  void start(uint64_t round, const TeamPlan& initial);
  /// A neighbour's plan after one of its iterations, buffered until the next
  /// iterate(). Ignored (false) outside the current round, from a robot that is not a
  /// neighbour, or of another shape.
  bool receive(int neighbour, uint64_t round, const TeamPlan& plan);
  /// Lines 3-19 once. Throws std::logic_error when no round is running or it finished.
  PlanIteration iterate(const TrajectoryGradient& own_objective);

  /// No round started yet, or k_p iterations done.
  bool finished() const { return !started_ || iteration_ >= options_.iterations; }
  uint64_t round() const { return round_; }
  int iteration() const { return iteration_; }
  const TeamPlan& plan() const { return plan_; }
  /// This robot's row X^i_{i, 1:T}: what it executes.
  std::vector<Eigen::Isometry3d> ownTrajectory() const { return plan_.trajectory(self_); }

 private:
  TeamPlanOptions options_;
  const CommunicationGraph graph_;
  int self_, horizon_;
  Se3Product manifold_;
  TeamPlan plan_;
  uint64_t round_ = 0;
  bool started_ = false;
  int iteration_ = 0;
  std::map<int, TeamPlan> buffer_;
};

}  // namespace roam

#endif
