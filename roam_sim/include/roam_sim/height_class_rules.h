#ifndef ROAM_SIM_HEIGHT_CLASS_RULES_H
#define ROAM_SIM_HEIGHT_CLASS_RULES_H

#include <cstdint>
#include <string>
#include <vector>

namespace roam {
namespace sim {

/// Labels the solid voxels of an unlabelled map (an OctoMap) by height.
///
/// Rule file: one rule per line, `#` starts a comment, blank lines are ignored.
///   band <class_id> <z_lo> <z_hi>   voxels with centre z in [z_lo, z_hi) get class_id
///   default <class_id>              voxels no band matches (exactly one such line)
/// A height is a number in metres (`1.5`), or `bottom` / `top` (the lowest / highest
/// face of the map's occupied voxels) optionally followed without spaces by `+x` or `-x`
/// (`bottom+0.3`, `top-0.3`). The first band that matches wins.
/// The default rules, with the office class ids (config/classes_office.yaml):
///   band 1 bottom bottom+0.3   # floor
///   band 3 top-0.3 top+1       # ceiling
///   default 2                  # wall
class HeightClassRules {
 public:
  /// floor below bottom + 0.3 m, ceiling above top - 0.3 m, wall otherwise.
  static HeightClassRules defaults();
  /// Parses rule text; throws std::runtime_error naming the line on a malformed rule.
  static HeightClassRules parse(const std::string& text);
  /// Reads and parses a rule file; throws std::runtime_error if it cannot be read.
  static HeightClassRules fromFile(const std::string& path);

  /// Class of a solid voxel with centre height z in a map spanning [bottom, top].
  uint16_t classify(double z, double bottom, double top) const;

 private:
  struct Height {
    enum Base { kAbsolute, kBottom, kTop } base;
    double offset;
    double resolve(double bottom, double top) const {
      return offset + (base == kBottom ? bottom : base == kTop ? top : 0.0);
    }
  };
  struct Band {
    uint16_t class_id;
    Height lo, hi;
  };
  static Height parseHeight(const std::string& word);

  std::vector<Band> bands_;
  uint16_t default_class_ = 0;
};

}  // namespace sim
}  // namespace roam

#endif
