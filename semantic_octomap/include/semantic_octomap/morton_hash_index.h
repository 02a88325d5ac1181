#ifndef SEMANTIC_OCTOMAP_MORTON_HASH_INDEX_H
#define SEMANTIC_OCTOMAP_MORTON_HASH_INDEX_H

#include <algorithm>
#include <cstdint>
#include <vector>

namespace roam {

/// Maps distinct Morton codes to dense indices 0, 1, 2, ... in insertion order:
/// an open-addressing hash table with linear probing. It replaces
/// std::unordered_set<OcTreeKey> in the insertion hot path (one cache miss per
/// probe instead of a node allocation per key) and keeps its memory between clouds.
class MortonHashIndex {
 public:
  static constexpr uint32_t kAbsent = 0xffffffffu;

  /// Index of `code`, inserting it if new; `inserted` tells which.
  uint32_t insert(uint64_t code, bool& inserted) {
    if ((codes_.size() + 1) * 2 > slots_.size()) grow();
    size_t slot = hash(code);
    while (true) {
      Slot& s = slots_[slot];
      if (s.index == kAbsent) {
        s = {code, static_cast<uint32_t>(codes_.size())};
        codes_.push_back(code);
        inserted = true;
        return s.index;
      }
      if (s.code == code) {
        inserted = false;
        return s.index;
      }
      slot = (slot + 1) & mask_;
    }
  }
  uint32_t find(uint64_t code) const {
    if (slots_.empty()) return kAbsent;
    size_t slot = hash(code);
    while (true) {
      const Slot& s = slots_[slot];
      if (s.index == kAbsent || s.code == code) return s.index;
      slot = (slot + 1) & mask_;
    }
  }
  size_t size() const { return codes_.size(); }
  /// The codes in insertion order (index i -> codes()[i]).
  const std::vector<uint64_t>& codes() const { return codes_; }
  /// Empties the index, keeping its capacity.
  void clear() {
    if (!codes_.empty()) std::fill(slots_.begin(), slots_.end(), Slot{0, kAbsent});
    codes_.clear();
  }

 private:
  size_t hash(uint64_t code) const {
    return static_cast<size_t>((code * 0x9E3779B97F4A7C15ULL) >> shift_) & mask_;
  }
  void grow() {
    const size_t capacity = slots_.empty() ? 1024 : slots_.size() * 2;
    slots_.assign(capacity, Slot{0, kAbsent});
    mask_ = capacity - 1;
    shift_ = 64;
    for (size_t c = capacity; c > 1; c >>= 1) --shift_;
    for (uint32_t i = 0; i < codes_.size(); ++i) {
      size_t slot = hash(codes_[i]);
      while (slots_[slot].index != kAbsent) slot = (slot + 1) & mask_;
      slots_[slot] = {codes_[i], i};
    }
  }

  /// The code sits in its slot, so a probe touches one cache line.
  struct Slot {
    uint64_t code;
    uint32_t index;
  };
  std::vector<Slot> slots_;
  std::vector<uint64_t> codes_;
  size_t mask_ = 0;
  int shift_ = 64;
};

}  // namespace roam

#endif
