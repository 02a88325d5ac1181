#include "roam_consensus/log_odds_expansion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roam {
namespace {

void collectLeaves(const SemanticOcTree& tree, const SemanticOcTreeNode* node, unsigned depth, uint64_t morton,
                   const LogOddsExpansion& expansion, LeafField& field) {
  if (!tree.nodeHasChildren(node)) {
    expansion.expand(node->semantics(), field.append(morton, depth));
    return;
  }
  // Child `pos` holds Morton bits 3 (15 - depth) .. +2 (morton.h: OctoMap's child index).
  const unsigned shift = 3 * (15 - depth);
  for (unsigned pos = 0; pos < 8; ++pos)
    if (tree.nodeChildExists(node, pos))
      collectLeaves(tree, tree.getNodeChild(node, pos), depth + 1, morton | (uint64_t(pos) << shift), expansion,
                    field);
}

}  // namespace

LogOddsExpansion::LogOddsExpansion(const ClassPalette& palette, int num_stored_classes)
    : palette_(palette), num_stored_(num_stored_classes) {
  if (num_stored_classes < 1 || num_stored_classes > SemanticModel::kMaxStoredClasses)
    throw std::invalid_argument("LogOddsExpansion: K_s must be 1..8");
  for (const SemanticClass& c : palette.classes()) ids_.push_back(c.id);
}

void LogOddsExpansion::expand(const SemanticLogOdds& s, float* h) const {
  const int K = numClasses(), rest = K - s.size();
  const float share = rest > 0 ? s.others() - std::log(static_cast<float>(rest)) : SemanticLogOdds::kEmpty;
  for (int k = 0; k < K; ++k) h[k] = share;
  for (const ClassLogOdds& e : s) h[palette_.indexOf(e.class_id)] = e.log_odds;
}

SemanticLogOdds LogOddsExpansion::truncate(const float* h) const {
  const int K = numClasses(), keep = std::min(num_stored_, K);
  // The K_s largest by insertion, most likely first, ties by smaller id.
  const auto before = [&](int a, int b) { return h[a] > h[b] || (h[a] == h[b] && ids_[a] < ids_[b]); };
  int top[SemanticModel::kMaxStoredClasses];
  int n = 0;
  for (int k = 0; k < K; ++k) {
    int pos = n;
    while (pos > 0 && before(k, top[pos - 1])) --pos;
    if (pos >= keep) continue;
    n = std::min(n + 1, keep);
    for (int m = n - 1; m > pos; --m) top[m] = top[m - 1];
    top[pos] = k;
  }
  const auto kept = [&](int k) { return std::find(top, top + n, k) != top + n; };
  double largest = -INFINITY;  // of the classes not kept
  for (int k = 0; k < K; ++k)
    if (!kept(k)) largest = std::max(largest, static_cast<double>(h[k]));
  // A kept class tied with one left out says nothing `others` does not: leave it out
  // too, so that equal classes (the prior, free space) are stored as Alg. 1 stores them.
  while (n > 0 && h[top[n - 1]] <= largest) --n;
  // others = log sum exp of the classes not kept, in double against cancellation.
  float others = SemanticLogOdds::kEmpty;
  if (n < K) {
    largest = -INFINITY;
    for (int k = 0; k < K; ++k)
      if (!kept(k)) largest = std::max(largest, static_cast<double>(h[k]));
    double sum = 0.0;
    for (int k = 0; k < K; ++k)
      if (!kept(k)) sum += std::exp(h[k] - largest);
    others = static_cast<float>(largest + std::log(sum));
  }
  ClassLogOdds entries[SemanticModel::kMaxStoredClasses];
  for (int m = 0; m < n; ++m) entries[m] = {ids_[top[m]], h[top[m]]};
  SemanticLogOdds s;
  s.assign(entries, n, others);
  return s;
}

LeafField LogOddsExpansion::field(const SemanticOcTree& tree) const {
  LeafField field(numClasses());
  if (tree.getRoot()) collectLeaves(tree, tree.getRoot(), 0, 0, *this, field);
  return field;
}

bool sameMapParameters(const SemanticOcTreeOptions& a, const SemanticOcTreeOptions& b) {
  return a.resolution == b.resolution && a.num_stored_classes == b.num_stored_classes && a.palette.sameIds(b.palette) &&
         a.sensor_model.prior_occupancy == b.sensor_model.prior_occupancy;
}

}  // namespace roam
