#ifndef SEMANTIC_OCTOMAP_LABELLED_CLOUD_H
#define SEMANTIC_OCTOMAP_LABELLED_CLOUD_H

#include <octomap/octomap_types.h>

#include <cstdint>
#include <vector>

#include "semantic_octomap/class_palette.h"

namespace roam {

/// A range-category observation set (Def. 1): end points with their class ids and,
/// optionally, colours (empty vector = no colour). Class 0 marks a free ray.
/// LabelledCloudIntegrator takes it in the map frame.
struct LabelledCloud {
  std::vector<octomap::point3d> points;
  std::vector<uint16_t> labels;
  std::vector<Rgb> colours;

  size_t size() const { return points.size(); }
  void clear() {
    points.clear();
    labels.clear();
    colours.clear();
  }
  void push_back(const octomap::point3d& p, uint16_t label) {
    points.push_back(p);
    labels.push_back(label);
  }
  void push_back(const octomap::point3d& p, uint16_t label, Rgb colour) {
    push_back(p, label);
    colours.push_back(colour);
  }
};

}  // namespace roam

#endif
