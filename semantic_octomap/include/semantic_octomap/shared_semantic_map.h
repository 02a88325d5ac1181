#ifndef SEMANTIC_OCTOMAP_SHARED_SEMANTIC_MAP_H
#define SEMANTIC_OCTOMAP_SHARED_SEMANTIC_MAP_H

// One robot's semantic octree shared, without copies, between the components of one
// process (the mapping, planning and consensus nodelets of a nodelet manager): many
// readers (planners) or one writer (the mapper) at a time.

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <utility>

#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// A SemanticOcTree behind a readers-writer lock, with a version that increases with
/// every write. Access is only through read() / write(), so nobody can keep a reference
/// to the tree outside the lock.
class SharedSemanticMap {
 public:
  explicit SharedSemanticMap(std::unique_ptr<SemanticOcTree> tree);

  /// Calls f(const SemanticOcTree&) under a shared lock and returns its result.
  template <class F>
  decltype(auto) read(F&& f) const {
    std::shared_lock<std::shared_mutex> lock(mutex_);
    return std::forward<F>(f)(static_cast<const SemanticOcTree&>(*tree_));
  }

  /// Calls f(SemanticOcTree&) under an exclusive lock, counts a new version and returns
  /// f's result.
  template <class F>
  decltype(auto) write(F&& f) {
    std::unique_lock<std::shared_mutex> lock(mutex_);
    version_.fetch_add(1, std::memory_order_relaxed);
    return std::forward<F>(f)(*tree_);
  }

  /// Number of write() calls so far (a change counter for caches).
  uint64_t version() const { return version_.load(std::memory_order_relaxed); }

 private:
  mutable std::shared_mutex mutex_;
  std::unique_ptr<SemanticOcTree> tree_;
  std::atomic<uint64_t> version_{0};
};

/// The process-wide directory of shared maps by name (the mapping nodelet uses its map
/// topic's resolved name, e.g. "/robot1/semantic_octomap"). A consumer in the same
/// process finds the map here; one in another process subscribes the topic instead.
class SharedMapDirectory {
 public:
  static SharedMapDirectory& instance();

  /// Makes `map` findable under `name`, replacing an earlier map of that name.
  void offer(const std::string& name, std::shared_ptr<SharedSemanticMap> map);
  /// Removes `name` if it still refers to `map` (a newer offer stays).
  void withdraw(const std::string& name, const SharedSemanticMap* map);
  /// The map offered under `name`, or nullptr.
  std::shared_ptr<SharedSemanticMap> find(const std::string& name) const;

 private:
  SharedMapDirectory() = default;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<SharedSemanticMap>> maps_;
};

}  // namespace roam

#endif
