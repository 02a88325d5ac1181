#include "roam_consensus/communication_graph.h"

#include <algorithm>
#include <stdexcept>

namespace roam {

Topology topologyFromString(const std::string& name) {
  if (name == "full") return Topology::kFull;
  if (name == "hierarchical") return Topology::kHierarchical;
  if (name == "ring") return Topology::kRing;
  if (name == "line") return Topology::kLine;
  throw std::invalid_argument("unknown topology '" + name + "' (full, hierarchical, ring, line)");
}

CommunicationGraph::CommunicationGraph(int robots, const std::vector<std::pair<int, int>>& edges) {
  if (robots < 1) throw std::invalid_argument("CommunicationGraph: a team has at least one robot");
  neighbours_.resize(robots);
  for (const auto& [i, j] : edges) {
    if (i < 0 || j < 0 || i >= robots || j >= robots || i == j)
      throw std::invalid_argument("CommunicationGraph: edge " + std::to_string(i) + "-" + std::to_string(j) +
                                  " is a self-loop or outside the team");
    if (adjacent(i, j)) throw std::invalid_argument("CommunicationGraph: repeated edge");
    neighbours_[i].push_back(j);
    neighbours_[j].push_back(i);
  }
  for (std::vector<int>& n : neighbours_) std::sort(n.begin(), n.end());
}

CommunicationGraph CommunicationGraph::make(Topology topology, int robots, int group_size) {
  if (group_size < 1) throw std::invalid_argument("CommunicationGraph: group size must be positive");
  std::vector<std::pair<int, int>> edges;
  switch (topology) {
    case Topology::kFull:
      for (int i = 0; i < robots; ++i)
        for (int j = i + 1; j < robots; ++j) edges.emplace_back(i, j);
      break;
    case Topology::kHierarchical:
      for (int leader = 0; leader < robots; leader += group_size) {
        for (int m = leader + 1; m < std::min(robots, leader + group_size); ++m) edges.emplace_back(leader, m);
        for (int other = leader + group_size; other < robots; other += group_size) edges.emplace_back(leader, other);
      }
      break;
    case Topology::kRing:
    case Topology::kLine:
      for (int i = 0; i + 1 < robots; ++i) edges.emplace_back(i, i + 1);
      if (topology == Topology::kRing && robots > 2) edges.emplace_back(robots - 1, 0);
      break;
  }
  return CommunicationGraph(robots, edges);
}

bool CommunicationGraph::adjacent(int i, int j) const {
  const std::vector<int>& n = neighbours_.at(i);
  return std::find(n.begin(), n.end(), j) != n.end();
}

double CommunicationGraph::weight(int i, int j) const {
  const auto metropolis = [this](int a, int b) {
    return 1.0 / (1.0 + static_cast<double>(std::max(neighbours_[a].size(), neighbours_[b].size())));
  };
  if (i != j) return adjacent(i, j) ? metropolis(i, j) : 0.0;
  double off = 0.0;
  for (int k : neighbours_.at(i)) off += metropolis(i, k);
  return 1.0 - off;
}

bool CommunicationGraph::connected() const {
  std::vector<char> seen(neighbours_.size(), 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  size_t reached = 1;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    for (int j : neighbours_[i])
      if (!seen[j]) {
        seen[j] = 1;
        ++reached;
        stack.push_back(j);
      }
  }
  return reached == neighbours_.size();
}

}  // namespace roam
