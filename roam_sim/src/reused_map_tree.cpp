#include "roam_sim/reused_map_tree.h"

#include <stdexcept>

namespace roam {
namespace sim {

ReusedMapTree::ReusedMapTree(ClassPalette palette) : palette_(std::move(palette)) {}

const SemanticOcTree& ReusedMapTree::load(const MapCodec::Decoded& map) {
  if (map.delta) throw std::invalid_argument("a delta is not a whole map");
  if (!tree_ || tree_->getResolution() != map.resolution ||
      tree_->model().num_stored_classes != map.num_stored_classes) {
    tree_.reset();
    SemanticOcTreeOptions options;
    options.resolution = map.resolution;
    options.num_stored_classes = map.num_stored_classes;
    options.palette = palette_;
    options.validate();
    tree_ = std::make_unique<SemanticOcTree>(options);
  }
  try {
    MapCodec::apply(map, *tree_);  // clears the previous map first
  } catch (...) {
    tree_->clear();
    throw;
  }
  return *tree_;
}

}  // namespace sim
}  // namespace roam
