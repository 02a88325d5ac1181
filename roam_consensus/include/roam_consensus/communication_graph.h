#ifndef ROAM_CONSENSUS_COMMUNICATION_GRAPH_H
#define ROAM_CONSENSUS_COMMUNICATION_GRAPH_H

#include <string>
#include <utility>
#include <vector>

namespace roam {

/// The network topologies of Sec. 6.6.2 (Fig. 6.8), and a line.
enum class Topology {
  kFull,          ///< every robot talks to every other
  kHierarchical,  ///< groups of robots talk to their leader, the leaders to each other
  kRing,          ///< each robot to the two next to it in the team order
  kLine,          ///< the ring without its closing edge
};
/// "full" | "hierarchical" | "ring" | "line"; throws std::invalid_argument.
Topology topologyFromString(const std::string& name);

/// The undirected communication graph G(V, E) of Sec. 6.2 over robots 0..|V|-1 (the
/// team order of the configuration) with the weighted adjacency A of (6.2): Metropolis
/// weights A_ij = 1 / (1 + max(deg i, deg j)) on edges, A_ii = 1 - sum_j A_ij, 0
/// elsewhere. A is symmetric and row-stochastic (Assumption 1), so with consensus step
/// eps in (0, 1] the step x_i + eps sum_j A_ij (x_j - x_i) keeps the team's average,
/// and every robot computes A from the topology alone.
class CommunicationGraph {
 public:
  /// Throws std::invalid_argument for fewer than one robot, an edge outside the team,
  /// a self-loop or a repeated edge.
  CommunicationGraph(int robots, const std::vector<std::pair<int, int>>& edges);

  /// A topology over `robots` robots. Hierarchical (Fig. 6.8 draws two teams of three
  /// for six robots): robot g * group_size leads robots g * group_size ..
  /// (g + 1) * group_size - 1, and the leaders are connected with each other.
  static CommunicationGraph make(Topology topology, int robots, int group_size = 3);

  int size() const { return static_cast<int>(neighbours_.size()); }
  /// N_i = {j != i : A_ij > 0}, ascending.
  const std::vector<int>& neighbours(int i) const { return neighbours_.at(i); }
  bool adjacent(int i, int j) const;
  /// A_ij.
  double weight(int i, int j) const;
  /// Every robot reaches every other (Sec. 6.2 assumes a connected graph).
  bool connected() const;

 private:
  std::vector<std::vector<int>> neighbours_;
};

}  // namespace roam

#endif
