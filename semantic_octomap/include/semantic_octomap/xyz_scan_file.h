#ifndef SEMANTIC_OCTOMAP_XYZ_SCAN_FILE_H
#define SEMANTIC_OCTOMAP_XYZ_SCAN_FILE_H

#include <octomap/octomap_types.h>

#include <string>
#include <vector>

namespace roam {

/// Reads a point file of "x y z" lines (e.g. OctoMap's scan.dat), plain or
/// bzip2-compressed (by the ".bz2" suffix). Throws std::runtime_error naming the
/// file and line on a malformed line or an unreadable file.
std::vector<octomap::point3d> readXyzScanFile(const std::string& path);

}  // namespace roam

#endif
