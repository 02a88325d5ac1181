#ifndef ROAM_CONSENSUS_DISTRIBUTED_OPTIMIZER_H
#define ROAM_CONSENSUS_DISTRIBUTED_OPTIMIZER_H

#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "roam_consensus/communication_graph.h"
#include "roam_consensus/riemannian_manifold.h"

namespace roam {

/// A neighbour's state as agent i sees it in Alg. 5 line 4: A_ij and x^j.
template <class Point>
struct WeightedNeighbour {
  double weight;
  const Point* state;
};

/// Alg. 5 line 4 at agent i: x~ = Exp_x(eps sum_j A_ij (-1/2 grad_x d^2(x, x^j))).
/// The dissertation writes the step as -eps grad phi = 2 eps sum_j A_ij Exp^-1(x^j);
/// here, as in Alg. 6 line 4 and Alg. 7 line 5, eps absorbs the 2 (eps here = 2 eps
/// there, so Theorem 1's eps < 2 / L reads eps < 4 / L).
template <class P, class T>
P consensusStep(const RiemannianManifold<P, T>& manifold, const P& x,
                const std::vector<WeightedNeighbour<P>>& neighbours, double epsilon) {
  T direction = manifold.zero(x);
  for (const WeightedNeighbour<P>& n : neighbours) direction += n.weight * manifold.consensusDirection(x, *n.state);
  return manifold.exp(x, epsilon * direction);
}

/// phi(x) of (6.2): sum over the edges {i, j} of A_ij d^2(x^i, x^j).
template <class P, class T>
double aggregateDistance(const RiemannianManifold<P, T>& manifold, const CommunicationGraph& graph,
                         const std::vector<P>& states) {
  double phi = 0.0;
  for (int i = 0; i < graph.size(); ++i)
    for (int j : graph.neighbours(i))
      if (j > i) phi += graph.weight(i, j) * manifold.distanceSquared(states[i], states[j]);
  return phi;
}

struct DistributedOptimizerOptions {
  double consensus_step = 0.1;  ///< eps of line 4 (in the convention of consensusStep)
  double gradient_step = 1.0;   ///< alpha^(k) = gradient_step / (k + 1) of line 6 (Robbins-Monro)
};

/// Alg. 5 for a whole network in one process (simulation, tests): every iteration
/// each agent takes the consensus step with its neighbours' states of iteration k,
/// then an ascent step on its own objective f^i at the result. Robots run the two
/// steps themselves (consensusStep and Exp of the gradient) on the states their
/// neighbours sent (MapConsensus, TeamPlanConsensus). The manifold and the graph must
/// outlive the optimiser.
template <class P, class T>
class DistributedRiemannianOptimizer {
 public:
  /// grad f^i at x (a tangent vector at x), the Riemannian gradient of agent i's objective.
  using LocalGradient = std::function<T(int agent, const P& x)>;

  DistributedRiemannianOptimizer(const RiemannianManifold<P, T>& manifold, const CommunicationGraph& graph,
                                 const DistributedOptimizerOptions& options)
      : manifold_(manifold), graph_(graph), options_(options) {
    if (!(options.consensus_step >= 0.0) || !(options.gradient_step >= 0.0))
      throw std::invalid_argument("DistributedRiemannianOptimizer: step sizes must not be negative");
  }

  /// One iteration k of lines 2-6 for every agent; `states` holds x^i(k), becomes x^i(k+1).
  void iterate(std::vector<P>& states, const LocalGradient& gradient) {
    if (static_cast<int>(states.size()) != graph_.size())
      throw std::invalid_argument("DistributedRiemannianOptimizer: one state per agent");
    const double alpha = options_.gradient_step / (iteration_ + 1);
    std::vector<P> next;
    next.reserve(states.size());
    std::vector<WeightedNeighbour<P>> neighbours;
    for (int i = 0; i < graph_.size(); ++i) {
      neighbours.clear();
      for (int j : graph_.neighbours(i)) neighbours.push_back({graph_.weight(i, j), &states[j]});
      const P mixed = consensusStep(manifold_, states[i], neighbours, options_.consensus_step);
      next.push_back(manifold_.exp(mixed, alpha * gradient(i, mixed)));
    }
    states = std::move(next);
    ++iteration_;
  }

  int iteration() const { return iteration_; }

 private:
  const RiemannianManifold<P, T>& manifold_;
  const CommunicationGraph& graph_;
  DistributedOptimizerOptions options_;
  int iteration_ = 0;
};

}  // namespace roam

#endif
