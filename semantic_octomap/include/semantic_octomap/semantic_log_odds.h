#ifndef SEMANTIC_OCTOMAP_SEMANTIC_LOG_ODDS_H
#define SEMANTIC_OCTOMAP_SEMANTIC_LOG_ODDS_H

#include <cstdint>
#include <limits>
#include <memory>

#include "semantic_octomap/semantic_model.h"

namespace roam {

/// One stored class: its id and log-odds h_k = log p(k) / p(free), eq. (3.3).
struct ClassLogOdds {
  uint16_t class_id;
  float log_odds;
  bool operator==(const ClassLogOdds& o) const {
    return class_id == o.class_id && log_odds == o.log_odds;
  }
};

/// The multi-class log-odds vector of one cell in the compressed form of Sec. 3.4:
/// the K_s most likely classes, sorted (log-odds descending, then id ascending), plus
/// `others` = log sum_{k in rest} exp(h_k) for the K - size() classes not stored.
/// `others` is -inf when every class is stored (the rest is empty).
///
/// A default-constructed value is the prior h_0 with occupancy log-odds 0: no class
/// stored, all occupied mass in `others`. Entries live on the heap so that free
/// cells, which store no class, cost no allocation.
class SemanticLogOdds {
 public:
  static constexpr float kEmpty = -std::numeric_limits<float>::infinity();

  SemanticLogOdds() = default;
  /// The prior h_0 whose occupancy log-odds is `others`.
  explicit SemanticLogOdds(float others) : others_(others) {}
  SemanticLogOdds(const SemanticLogOdds& rhs);
  SemanticLogOdds& operator=(const SemanticLogOdds& rhs);
  SemanticLogOdds(SemanticLogOdds&&) noexcept = default;
  SemanticLogOdds& operator=(SemanticLogOdds&&) noexcept = default;

  int size() const { return size_; }
  const ClassLogOdds& operator[](int i) const { return entries_[i]; }
  const ClassLogOdds* begin() const { return entries_.get(); }
  const ClassLogOdds* end() const { return entries_.get() + size_; }
  float others() const { return others_; }
  /// Stored entry for a class id, or nullptr.
  const ClassLogOdds* find(uint16_t class_id) const;
  /// Most likely stored class id, or 0 (free) when none is stored.
  uint16_t mostLikelyClass() const { return size_ ? entries_[0].class_id : 0; }

  /// Occupancy log-odds log p(occupied) / p(free) = log sum_{k>0} exp(h_k).
  float occupancyLogOdds() const;

  /// Alg. 1, "z indicates free": every class += phi_minus, then clamp.
  void integrateMiss(const SemanticModel& model);
  /// Alg. 1 for a hit labelled `class_id` (which must be a palette class): lines 4-12.
  void integrateHit(uint16_t class_id, const SemanticModel& model);

  /// Alg. 2 generalised to the n (1..8) existing children of an inner node: the
  /// average of the children's log-odds vectors, truncated to K_s classes.
  static SemanticLogOdds fuse(const SemanticLogOdds* const* children, int n,
                              const SemanticModel& model);

  /// Replace the content (decoders). Entries are sorted here; the caller validates.
  void assign(const ClassLogOdds* entries, int n, float others);

  /// Bytes held on the heap.
  size_t heapBytes() const { return size_ * sizeof(ClassLogOdds); }

  bool operator==(const SemanticLogOdds& rhs) const;
  bool operator!=(const SemanticLogOdds& rhs) const { return !(*this == rhs); }

 private:
  void reserveEntries(int n);
  void clampAndSort(const SemanticModel& model);

  std::unique_ptr<ClassLogOdds[]> entries_;
  float others_ = 0.0f;
  uint8_t size_ = 0;
};

/// The largest change of any class log-odds between two cells of a K-class palette,
/// max_k |a_k - b_k|, each read as Sec. 3.4 stores it: a class not stored holds an even
/// share of `others`, others - log(K - size()). Delta messages compare leaves by it.
float maxLogOddsDifference(const SemanticLogOdds& a, const SemanticLogOdds& b, int num_classes);

/// log(exp(a) + exp(b)), exact for -inf arguments.
inline float logAddExp(float a, float b) {
  if (a < b) std::swap(a, b);
  if (b == SemanticLogOdds::kEmpty) return a;
  return a + std::log1p(std::exp(b - a));
}

}  // namespace roam

#endif
