#include "semantic_octomap/shared_semantic_map.h"

#include <stdexcept>

namespace roam {

SharedSemanticMap::SharedSemanticMap(std::unique_ptr<SemanticOcTree> tree) : tree_(std::move(tree)) {
  if (!tree_) throw std::invalid_argument("SharedSemanticMap: no tree");
}

SharedMapDirectory& SharedMapDirectory::instance() {
  static SharedMapDirectory directory;
  return directory;
}

void SharedMapDirectory::offer(const std::string& name, std::shared_ptr<SharedSemanticMap> map) {
  if (name.empty() || !map) throw std::invalid_argument("SharedMapDirectory::offer: empty name or no map");
  std::lock_guard<std::mutex> lock(mutex_);
  maps_[name] = std::move(map);
}

void SharedMapDirectory::withdraw(const std::string& name, const SharedSemanticMap* map) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = maps_.find(name);
  if (it != maps_.end() && it->second.get() == map) maps_.erase(it);
}

std::shared_ptr<SharedSemanticMap> SharedMapDirectory::find(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = maps_.find(name);
  return it == maps_.end() ? nullptr : it->second;
}

}  // namespace roam
