#include "semantic_octomap/xyz_scan_file.h"

#include <bzlib.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace roam {
namespace {

std::string readBzip2(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw std::runtime_error("cannot open '" + path + "'");
  int error = BZ_OK;
  BZFILE* bz = BZ2_bzReadOpen(&error, file.get(), 0, 0, nullptr, 0);
  if (error != BZ_OK) throw std::runtime_error("'" + path + "' is not a bzip2 file");
  std::string text;
  char buffer[1 << 16];
  while (error == BZ_OK) {
    const int n = BZ2_bzRead(&error, bz, buffer, sizeof(buffer));
    if (error == BZ_OK || error == BZ_STREAM_END) text.append(buffer, n);
  }
  BZ2_bzReadClose(nullptr, bz);
  if (error != BZ_STREAM_END) throw std::runtime_error("'" + path + "': corrupt bzip2 data");
  return text;
}

std::string readPlain(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot open '" + path + "'");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

std::vector<octomap::point3d> readXyzScanFile(const std::string& path) {
  const bool bz2 = path.size() > 4 && path.compare(path.size() - 4, 4, ".bz2") == 0;
  const std::string text = bz2 ? readBzip2(path) : readPlain(path);
  std::vector<octomap::point3d> points;
  std::istringstream lines(text);
  std::string line;
  size_t number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    std::istringstream fields(line);
    float x, y, z;
    if (!(fields >> x >> y >> z))
      throw std::runtime_error("'" + path + "' line " + std::to_string(number) + ": expected 'x y z'");
    points.emplace_back(x, y, z);
  }
  return points;
}

}  // namespace roam
