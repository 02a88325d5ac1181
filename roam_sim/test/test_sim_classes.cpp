// The simulator's class ids must be those of the mapping's class palettes.
#include "roam_sim/sim_classes.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <string>

namespace roam {
namespace sim {
namespace {

/// id -> name of the `- {id: N, name: NAME, ...}` entries of a palette file.
std::map<int, std::string> readPalette(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  const std::regex entry(R"(^\s*-\s*\{\s*id:\s*(\d+)\s*,\s*name:\s*([A-Za-z_]+)\s*,)");
  std::map<int, std::string> palette;
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, entry)) palette[std::stoi(m[1])] = m[2];
  return palette;
}

TEST(SimClasses, VillageIdsMatchThePalette) {
  using namespace village;
  const std::map<int, std::string> expected = {
      {kAsphalt, "asphalt"}, {kDirtRoad, "dirt_road"},       {kGrass, "grass"}, {kBuilding, "building"},
      {kTree, "tree"},       {kCar, "car"}, {kStreetLight, "street_light"}, {kFence, "fence"}, {kBleachers, "bleachers"}};
  EXPECT_EQ(readPalette(ROAM_CONFIG_DIR "/classes_village.yaml"), expected);
}

TEST(SimClasses, OfficeIdsMatchThePalette) {
  using namespace office;
  const std::map<int, std::string> expected = {{kFloor, "floor"}, {kWall, "wall"},   {kCeiling, "ceiling"},
                                               {kDoor, "door"},   {kTable, "table"}, {kChair, "chair"},
                                               {kCabinet, "cabinet"}};
  EXPECT_EQ(readPalette(ROAM_CONFIG_DIR "/classes_office.yaml"), expected);
}

}  // namespace
}  // namespace sim
}  // namespace roam
