#ifndef SEMANTIC_OCTOMAP_MAP_FILE_H
#define SEMANTIC_OCTOMAP_MAP_FILE_H

#include <memory>
#include <string>

#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// Writes `tree` to `path` (.ot) so that a crash or a power cut never leaves half a
/// map: writeFileAtomically(path, mapFileBytes(tree)).
void saveMapFile(const SemanticOcTree& tree, const std::string& path);

/// The .ot file of `tree` (SemanticOcTree::write) in memory, so that a caller holding
/// the map's lock can release it before the slow part, the disk.
std::string mapFileBytes(const SemanticOcTree& tree);

/// Writes `bytes` into a temporary file beside `path`, flushes it to the disk (fsync),
/// renames it over `path` and syncs the directory entry. Throws std::runtime_error
/// naming the file; then `path` is as it was and no temporary file remains.
void writeFileAtomically(const std::string& path, const std::string& bytes);

/// Reads a map file that must suit a map with the options `expected`: the same
/// resolution, class ids and K_s (its sensor model may differ: the reader's stays in
/// force for what it inserts next). Throws std::runtime_error saying why not.
std::unique_ptr<SemanticOcTree> loadMatchingMapFile(const std::string& path, const SemanticOcTreeOptions& expected);

}  // namespace roam

#endif
