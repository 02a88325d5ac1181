#ifndef SEMANTIC_OCTOMAP_CLASS_PALETTE_H
#define SEMANTIC_OCTOMAP_CLASS_PALETTE_H

#include <cstdint>
#include <string>
#include <vector>

namespace roam {

/// An RGB colour, for display only (class identity is the integer id).
struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};

/// Class id 0 is the free class of the dissertation (K = {0, 1, ..., K}, Sec. 3.2);
/// a palette lists the occupied classes only.
constexpr uint16_t kFreeClassId = 0;

struct SemanticClass {
  uint16_t id = 0;
  std::string name;
  Rgb colour;
};

/// The occupied semantic classes a map knows: id -> name -> colour.
/// Ids are arbitrary non-zero integers (not necessarily contiguous).
class ClassPalette {
 public:
  /// A palette with one class (id 1, "occupied"): the map then behaves as a plain OcTree.
  ClassPalette();
  /// Throws std::invalid_argument on an empty list, id 0 or a repeated id.
  explicit ClassPalette(std::vector<SemanticClass> classes);

  int size() const { return static_cast<int>(classes_.size()); }
  bool contains(uint16_t id) const { return indexOf(id) >= 0; }
  /// Position of id in classes(), or -1.
  int indexOf(uint16_t id) const {
    return id < lookup_.size() ? lookup_[id] : -1;
  }
  const SemanticClass& at(int index) const { return classes_.at(index); }
  const std::vector<SemanticClass>& classes() const { return classes_; }
  /// Colour of a class id; grey for ids not in the palette.
  Rgb colourOf(uint16_t id) const;

  bool sameIds(const ClassPalette& other) const;
  bool operator==(const ClassPalette& other) const;

 private:
  std::vector<SemanticClass> classes_;
  std::vector<int> lookup_;  // id -> index, -1 when absent
};

}  // namespace roam

#endif
