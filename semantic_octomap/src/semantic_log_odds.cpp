#include "semantic_octomap/semantic_log_odds.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

namespace roam {
namespace {

constexpr int kMaxCandidates = SemanticModel::kMaxStoredClasses + 1;

// Canonical order: most likely first; ties by class id so equal content compares equal.
inline bool before(const ClassLogOdds& a, const ClassLogOdds& b) {
  return a.log_odds > b.log_odds || (a.log_odds == b.log_odds && a.class_id < b.class_id);
}

// Insertion sort: the arrays hold at most a few entries and are nearly sorted.
void sortEntries(ClassLogOdds* e, int n) {
  for (int i = 1; i < n; ++i) {
    const ClassLogOdds v = e[i];
    int j = i - 1;
    while (j >= 0 && before(v, e[j])) {
      e[j + 1] = e[j];
      --j;
    }
    e[j + 1] = v;
  }
}

inline float clampTo(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }

}  // namespace

SemanticLogOdds::SemanticLogOdds(const SemanticLogOdds& rhs) : others_(rhs.others_), size_(rhs.size_) {
  if (size_) {
    entries_.reset(new ClassLogOdds[size_]);
    std::memcpy(entries_.get(), rhs.entries_.get(), size_ * sizeof(ClassLogOdds));
  }
}

SemanticLogOdds& SemanticLogOdds::operator=(const SemanticLogOdds& rhs) {
  if (this != &rhs) assign(rhs.entries_.get(), rhs.size_, rhs.others_);
  return *this;
}

void SemanticLogOdds::reserveEntries(int n) {
  if (n != size_) entries_.reset(n ? new ClassLogOdds[n] : nullptr);
  size_ = static_cast<uint8_t>(n);
}

void SemanticLogOdds::assign(const ClassLogOdds* entries, int n, float others) {
  if (entries == entries_.get()) {
    others_ = others;
    return;
  }
  reserveEntries(n);
  if (n) std::memcpy(entries_.get(), entries, n * sizeof(ClassLogOdds));
  sortEntries(entries_.get(), n);
  others_ = others;
}

const ClassLogOdds* SemanticLogOdds::find(uint16_t class_id) const {
  for (int i = 0; i < size_; ++i)
    if (entries_[i].class_id == class_id) return &entries_[i];
  return nullptr;
}

float SemanticLogOdds::occupancyLogOdds() const {
  if (size_ == 0) return others_;
  float m = entries_[0].log_odds;  // sorted: the largest stored value
  if (others_ > m) m = others_;
  float sum = 0.0f;
  for (int i = 0; i < size_; ++i) sum += std::exp(entries_[i].log_odds - m);
  if (others_ != kEmpty) sum += std::exp(others_ - m);
  return m + std::log(sum);
}

void SemanticLogOdds::clampAndSort(const SemanticModel& model) {
  const float lo = model.clamp_min, hi = model.clamp_max;
  for (int i = 0; i < size_; ++i) entries_[i].log_odds = clampTo(entries_[i].log_odds, lo, hi);
  if (others_ != kEmpty) others_ = clampTo(others_, lo, hi);
  sortEntries(entries_.get(), size_);
}

void SemanticLogOdds::integrateMiss(const SemanticModel& model) {
  const float phi = model.phi_minus;
  for (int i = 0; i < size_; ++i) entries_[i].log_odds += phi;
  if (others_ != kEmpty) others_ += phi;
  clampAndSort(model);
}

void SemanticLogOdds::integrateHit(uint16_t class_id, const SemanticModel& model) {
  const SemanticModel& s = model;
  for (int i = 0; i < size_; ++i) {
    if (entries_[i].class_id != class_id) continue;
    // Alg. 1 line 4: the observed class is stored; update with phi+ + E_{y+1} psi+.
    for (int j = 0; j < size_; ++j) entries_[j].log_odds += s.phi_plus;
    entries_[i].log_odds += s.psi_plus;
    if (others_ != kEmpty) others_ += s.phi_plus;
    clampAndSort(model);
    return;
  }

  // Alg. 1 lines 6-11: the class enters from `others`. `rest` classes share `others`;
  // under the uniform split of the prior h_0 the observed class holds the portion
  // alpha = 1 / rest of it.
  const int rest = model.num_classes - size_;
  assert(rest >= 1 && "integrateHit: class id outside the palette");
  if (rest < 1) return;
  const float h_aux = others_ - std::log(static_cast<float>(rest));
  others_ = rest == 1 ? kEmpty
                      : others_ + s.phi_plus + std::log1p(-1.0f / static_cast<float>(rest));

  ClassLogOdds candidates[kMaxCandidates];
  int n = size_;
  for (int j = 0; j < n; ++j) candidates[j] = {entries_[j].class_id, entries_[j].log_odds + s.phi_plus};
  candidates[n++] = {class_id, h_aux + s.phi_plus + s.psi_plus};
  sortEntries(candidates, n);
  if (n > model.num_stored_classes) {
    // Line 11: the least likely candidate joins `others`.
    --n;
    others_ = logAddExp(others_, candidates[n].log_odds);
  }
  reserveEntries(n);
  std::memcpy(entries_.get(), candidates, n * sizeof(ClassLogOdds));
  clampAndSort(model);
}

SemanticLogOdds SemanticLogOdds::fuse(const SemanticLogOdds* const* children, int n,
                                      const SemanticModel& model) {
  assert(n >= 1 && n <= 8);
  // K_f: the classes stored by any child (Alg. 2 line 2).
  uint16_t ids[8 * SemanticModel::kMaxStoredClasses];
  int num_ids = 0;
  for (int c = 0; c < n; ++c)
    for (const ClassLogOdds& e : *children[c]) {
      bool seen = false;
      for (int i = 0; i < num_ids && !seen; ++i) seen = ids[i] == e.class_id;
      if (!seen) ids[num_ids++] = e.class_id;
    }

  // Alg. 2 line 5 slices a child's `others` into equal parts for the classes it does
  // not store. We slice by the true number of classes in it (rest = K - size), the
  // same uniform assumption as alpha in Alg. 1; the dissertation's 1 + |K_f| - size
  // would invent mass for classes a small palette does not have.
  const int K = model.num_classes;
  double share[8];
  for (int c = 0; c < n; ++c) {
    const int rest = K - children[c]->size();
    share[c] = rest > 0 ? children[c]->others_ - std::log(static_cast<double>(rest)) : 0.0;
  }

  ClassLogOdds candidates[8 * SemanticModel::kMaxStoredClasses];
  for (int i = 0; i < num_ids; ++i) {
    double sum = 0.0;
    for (int c = 0; c < n; ++c) {
      const ClassLogOdds* e = children[c]->find(ids[i]);
      sum += e ? e->log_odds : share[c];
    }
    candidates[i] = {ids[i], static_cast<float>(sum / n)};
  }
  sortEntries(candidates, num_ids);

  // Line 11: the classes in no child's list keep the average of the children's
  // remaining `others`, others_c + log(remaining / rest_c).
  const int remaining = K - num_ids;
  float others = kEmpty;
  if (remaining > 0) {
    double sum = 0.0;
    for (int c = 0; c < n; ++c) {
      const int rest = K - children[c]->size();
      sum += children[c]->others_ + std::log(static_cast<double>(remaining) / rest);
    }
    others = static_cast<float>(sum / n);
  }
  // Lines 12-13: classes beyond K_s join `others`.
  const int kept = std::min(num_ids, model.num_stored_classes);
  for (int i = kept; i < num_ids; ++i) others = logAddExp(others, candidates[i].log_odds);

  SemanticLogOdds fused;
  fused.reserveEntries(kept);
  if (kept) std::memcpy(fused.entries_.get(), candidates, kept * sizeof(ClassLogOdds));
  fused.others_ = others;
  fused.clampAndSort(model);
  return fused;
}

float maxLogOddsDifference(const SemanticLogOdds& a, const SemanticLogOdds& b, int num_classes) {
  const auto share = [num_classes](const SemanticLogOdds& s) {
    const int rest = num_classes - s.size();
    return rest > 0 ? s.others() - std::log(static_cast<float>(rest)) : SemanticLogOdds::kEmpty;
  };
  const float share_a = share(a), share_b = share(b);
  float largest = 0.0f;
  int in_either = a.size();
  for (const ClassLogOdds& e : a) {
    const ClassLogOdds* o = b.find(e.class_id);
    largest = std::max(largest, std::fabs(e.log_odds - (o ? o->log_odds : share_b)));
  }
  for (const ClassLogOdds& e : b) {
    if (a.find(e.class_id)) continue;
    ++in_either;
    largest = std::max(largest, std::fabs(e.log_odds - share_a));
  }
  // The classes neither cell stores hold the two shares.
  if (in_either < num_classes) largest = std::max(largest, std::fabs(share_a - share_b));
  return largest;
}

bool SemanticLogOdds::operator==(const SemanticLogOdds& rhs) const {
  if (size_ != rhs.size_ || others_ != rhs.others_) return false;
  for (int i = 0; i < size_; ++i)
    if (!(entries_[i] == rhs.entries_[i])) return false;
  return true;
}

}  // namespace roam
