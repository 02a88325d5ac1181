#include "semantic_octomap/class_palette.h"

#include <stdexcept>

namespace roam {

ClassPalette::ClassPalette() : ClassPalette({{1, "occupied", {128, 128, 128}}}) {}

ClassPalette::ClassPalette(std::vector<SemanticClass> classes) : classes_(std::move(classes)) {
  if (classes_.empty()) throw std::invalid_argument("ClassPalette: no classes given");
  for (size_t i = 0; i < classes_.size(); ++i) {
    const uint16_t id = classes_[i].id;
    if (id == kFreeClassId)
      throw std::invalid_argument("ClassPalette: class id 0 is reserved for free space ('" +
                                  classes_[i].name + "')");
    if (id >= lookup_.size()) lookup_.resize(id + 1, -1);
    if (lookup_[id] >= 0)
      throw std::invalid_argument("ClassPalette: class id " + std::to_string(id) + " listed twice");
    lookup_[id] = static_cast<int>(i);
  }
}

Rgb ClassPalette::colourOf(uint16_t id) const {
  const int index = indexOf(id);
  return index < 0 ? Rgb{127, 127, 127} : classes_[index].colour;
}

bool ClassPalette::sameIds(const ClassPalette& other) const {
  if (classes_.size() != other.classes_.size()) return false;
  for (size_t i = 0; i < classes_.size(); ++i)
    if (classes_[i].id != other.classes_[i].id) return false;
  return true;
}

bool ClassPalette::operator==(const ClassPalette& other) const {
  if (!sameIds(other)) return false;
  for (size_t i = 0; i < classes_.size(); ++i)
    if (classes_[i].name != other.classes_[i].name || classes_[i].colour != other.classes_[i].colour)
      return false;
  return true;
}

}  // namespace roam
