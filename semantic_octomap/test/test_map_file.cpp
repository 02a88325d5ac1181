// Map files: atomic saving (nothing half written, no temporary left behind) and loading
// that refuses maps of another shape.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/map_file.h"
#include "temp_dir_test.h"
#include "test_helpers.h"

namespace roam {
namespace {

std::vector<uint8_t> contents(const SemanticOcTree& tree) { return MapCodec::encode(tree, MapEncodeOptions{false, 0, false}); }

/// A fresh directory under /tmp, removed with everything in it at the end.
class MapFileTest : public test::TempDirTest {
 protected:
  /// The names in the directory.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    FILE* ls = ::popen(("ls -A '" + dir_ + "'").c_str(), "r");
    char line[512];
    while (ls && std::fgets(line, sizeof line, ls)) names.emplace_back(std::string(line).substr(0, std::string(line).size() - 1));
    if (ls) ::pclose(ls);
    return names;
  }
};

TEST_F(MapFileTest, SavedMapLoadsBackAndReplacesTheOldFileWhole) {
  SemanticOcTree first(test::makeOptions(3, 2)), second(test::makeOptions(3, 2));
  test::fillRandomScene(first, 1);
  test::fillRandomScene(second, 2, 6);
  const std::string path = dir_ + "/map.ot";
  saveMapFile(first, path);
  EXPECT_EQ(contents(*loadMatchingMapFile(path, first.options())), contents(first));
  saveMapFile(second, path);
  EXPECT_EQ(contents(*loadMatchingMapFile(path, first.options())), contents(second));
  EXPECT_EQ(entries(), std::vector<std::string>{"map.ot"});  // no temporary left
}

TEST_F(MapFileTest, AFailedSaveLeavesNoFileAndKeepsWhatWasThere) {
  SemanticOcTree tree(test::makeOptions(3, 2));
  test::fillRandomScene(tree, 3);
  EXPECT_THROW(saveMapFile(tree, dir_ + "/missing/map.ot"), std::runtime_error);
  EXPECT_THROW(saveMapFile(tree, ""), std::runtime_error);
  // A directory in the way: the rename fails, the directory and its content stay.
  ASSERT_EQ(::mkdir((dir_ + "/map.ot").c_str(), 0755), 0);
  std::ofstream(dir_ + "/map.ot/keep") << "x";
  EXPECT_THROW(saveMapFile(tree, dir_ + "/map.ot"), std::runtime_error);
  EXPECT_EQ(entries(), std::vector<std::string>{"map.ot"});
  EXPECT_TRUE(std::ifstream(dir_ + "/map.ot/keep").good());
}

TEST_F(MapFileTest, LoadRefusesOtherShapesAndBrokenFiles) {
  SemanticOcTree tree(test::makeOptions(3, 2));
  test::fillRandomScene(tree, 4);
  const std::string path = dir_ + "/map.ot";
  saveMapFile(tree, path);
  EXPECT_THROW(loadMatchingMapFile(path, test::makeOptions(3, 2, 0.1)), std::runtime_error);  // resolution
  EXPECT_THROW(loadMatchingMapFile(path, test::makeOptions(4, 2)), std::runtime_error);       // classes
  EXPECT_THROW(loadMatchingMapFile(path, test::makeOptions(3, 3)), std::runtime_error);       // K_s
  EXPECT_THROW(loadMatchingMapFile(dir_ + "/none.ot", tree.options()), std::runtime_error);
  // Cut in half, as a crash during a plain (non-atomic) write would leave it.
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir_ + "/half.ot", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_THROW(loadMatchingMapFile(dir_ + "/half.ot", tree.options()), std::runtime_error);
}

}  // namespace
}  // namespace roam
