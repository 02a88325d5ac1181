#include "semantic_octomap/map_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace roam {

namespace {

std::runtime_error systemError(const std::string& what, const std::string& path) {
  return std::runtime_error(what + " '" + path + "': " + std::strerror(errno));
}

std::string directoryOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

/// Writes all of `bytes` to a new file and syncs it; removes it again on failure.
void writeSynced(const std::string& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw systemError("cannot create", path);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::runtime_error error = systemError("cannot write", path);
      ::close(fd);
      std::remove(path.c_str());
      throw error;
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::runtime_error error = systemError("cannot sync", path);
    std::remove(path.c_str());
    throw error;
  }
}

}  // namespace

void saveMapFile(const SemanticOcTree& tree, const std::string& path) { writeFileAtomically(path, mapFileBytes(tree)); }

std::string mapFileBytes(const SemanticOcTree& tree) {
  std::ostringstream stream(std::ios::binary);
  if (!tree.write(stream)) throw std::runtime_error("cannot serialise the map");
  return stream.str();
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  if (path.empty()) throw std::runtime_error("cannot save to an empty path");
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  writeSynced(temporary, bytes);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::runtime_error error = systemError("cannot rename '" + temporary + "' to", path);
    std::remove(temporary.c_str());
    throw error;
  }
  // The rename itself is durable only once the directory is on disk too.
  const std::string directory = directoryOf(path);
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw systemError("saved, but cannot open the directory of", path);
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) throw systemError("saved, but cannot sync the directory of", path);
}

std::unique_ptr<SemanticOcTree> loadMatchingMapFile(const std::string& path, const SemanticOcTreeOptions& expected) {
  std::unique_ptr<SemanticOcTree> loaded = SemanticOcTree::readFile(path);
  const SemanticOcTreeOptions& o = loaded->options();
  if (o.resolution != expected.resolution || !o.palette.sameIds(expected.palette) ||
      o.num_stored_classes != expected.num_stored_classes)
    throw std::runtime_error("the map in '" + path + "' (resolution " + std::to_string(o.resolution) + " m, " +
                             std::to_string(o.palette.size()) + " classes, K_s " +
                             std::to_string(o.num_stored_classes) + ") does not match this map's (resolution " +
                             std::to_string(expected.resolution) + " m, " + std::to_string(expected.palette.size()) +
                             " classes, K_s " + std::to_string(expected.num_stored_classes) + ")");
  return loaded;
}

}  // namespace roam
