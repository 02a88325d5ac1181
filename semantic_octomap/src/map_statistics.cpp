#include "semantic_octomap/map_statistics.h"

#include <algorithm>
#include <cmath>

namespace roam {

ClassPmf classPmf(const SemanticLogOdds& s, int num_classes) {
  ClassPmf pmf;
  pmf.others_count = num_classes - s.size();
  // Softmax with the largest log-odds subtracted for stability; the free element is 0.
  double m = 0.0;
  for (const ClassLogOdds& e : s) m = std::max(m, static_cast<double>(e.log_odds));
  if (s.others() != SemanticLogOdds::kEmpty) m = std::max(m, static_cast<double>(s.others()));
  double total = std::exp(-m);
  pmf.free = total;
  for (const ClassLogOdds& e : s) {
    const double p = std::exp(e.log_odds - m);
    pmf.stored.emplace_back(e.class_id, p);
    total += p;
  }
  if (s.others() != SemanticLogOdds::kEmpty) {
    pmf.others = std::exp(s.others() - m);
    total += pmf.others;
  }
  pmf.free /= total;
  for (auto& entry : pmf.stored) entry.second /= total;
  pmf.others /= total;
  return pmf;
}

double cellEntropy(const SemanticLogOdds& s, int num_classes) {
  const ClassPmf pmf = classPmf(s, num_classes);
  auto term = [](double p) { return p > 0.0 ? -p * std::log(p) : 0.0; };
  double h = term(pmf.free);
  for (const auto& entry : pmf.stored) h += term(entry.second);
  if (pmf.others_count > 0 && pmf.others > 0.0)
    h += -pmf.others * std::log(pmf.others / pmf.others_count);
  return h;
}

MapStatistics computeStatistics(const SemanticOcTree& tree) {
  MapStatistics stats;
  stats.memory_bytes = tree.memoryUsage();
  const int K = tree.model().num_classes;
  const unsigned max_depth = tree.getTreeDepth();
  double entropy_sum = 0.0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    ++stats.leaves;
    const double voxels = std::ldexp(1.0, 3 * static_cast<int>(max_depth - it.getDepth()));
    stats.voxels += voxels;
    entropy_sum += voxels * cellEntropy(it->semantics(), K);
  }
  stats.inner_nodes = tree.size() - stats.leaves;
  stats.normalised_entropy = stats.voxels > 0.0 ? entropy_sum / stats.voxels : 0.0;
  return stats;
}

}  // namespace roam
