// loadWorld builds exactly what the generator / file loader it names builds, with the
// documented defaults, and refuses malformed specs with the documented exceptions.
#include "roam_sim/world_loader.h"

#include "roam_sim/octomap_world.h"
#include "roam_sim/office_world.h"
#include "roam_sim/sim_classes.h"
#include "roam_sim/village_world.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace roam {
namespace sim {
namespace {

const std::string kBuilding = ROAM_SHARED_DIR "/data/octomap_geb079.bt";

void expectSameWorld(const VoxelWorld& a, const VoxelWorld& b) {
  EXPECT_DOUBLE_EQ(a.resolution(), b.resolution());
  EXPECT_TRUE(a.minCorner().isApprox(b.minCorner()));
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.classCounts(), b.classCounts());
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(WorldLoader, OfficeIsMakeOfficeWithTheSpecsSeedSizeAndResolution) {
  WorldSpec spec;
  spec.world = "office";
  spec.seed = 3;
  spec.size = 14.0;
  spec.resolution = 0.1;
  const LoadedWorld loaded = loadWorld(spec);
  OfficeOptions options;
  options.resolution = 0.1;
  expectSameWorld(loaded.world, makeOffice(3, 14.0, options));
  EXPECT_TRUE(contains(loaded.description, "office (seed 3, 14 m): 0.100 m voxels, ")) << loaded.description;
  EXPECT_TRUE(contains(loaded.description, std::to_string(loaded.world.solidVoxelCount()) + " solid"))
      << loaded.description;

  spec.seed = 4;  // another seed, another world
  EXPECT_NE(loadWorld(spec).world.classCounts(), loaded.world.classCounts());

  spec.seed = 3;  // wider doors: fewer wall voxels, the same otherwise
  spec.door_width = 1.6;
  options.door_width = 1.6;
  expectSameWorld(loadWorld(spec).world, makeOffice(3, 14.0, options));
  EXPECT_LT(loadWorld(spec).world.solidVoxelCount(), loaded.world.solidVoxelCount());
}

TEST(WorldLoader, DefaultsAre30MOfficeAnd100MVillageAt5Cm) {
  WorldSpec office;
  office.resolution = 0.2;  // coarse: only the default size is checked here
  const LoadedWorld o = loadWorld(office);
  EXPECT_DOUBLE_EQ(o.world.minCorner().x(), -15.0);
  EXPECT_DOUBLE_EQ(o.world.minCorner().y(), -15.0);

  WorldSpec village;
  village.world = "village";
  village.resolution = 0.4;
  const LoadedWorld v = loadWorld(village);
  EXPECT_DOUBLE_EQ(v.world.minCorner().x(), -50.0);
  VillageOptions options;
  options.resolution = 0.4;
  expectSameWorld(v.world, makeVillage(0, 100.0, options));

  office.resolution = 0.0;
  office.size = 12.0;
  EXPECT_DOUBLE_EQ(loadWorld(office).world.resolution(), 0.05);
  EXPECT_EQ(WorldSpec().world, "office");
}

TEST(WorldLoader, OctomapFileAtItsOwnResolutionOrTheSpecsWithRules) {
  WorldSpec spec;
  spec.world = kBuilding;
  const LoadedWorld own = loadWorld(spec);
  expectSameWorld(own.world, loadOctomapWorld(kBuilding));
  EXPECT_TRUE(contains(own.description, kBuilding + ": ")) << own.description;

  // Every solid voxel one class: the rule file is used.
  const std::string rules = ::testing::TempDir() + "world_loader_rules_" + std::to_string(::getpid()) + ".txt";
  std::ofstream(rules) << "band 7 bottom top+1\ndefault 7\n";
  spec.class_rules = rules;
  spec.resolution = 0.2;
  const LoadedWorld labelled = loadWorld(spec);
  std::remove(rules.c_str());
  EXPECT_DOUBLE_EQ(labelled.world.resolution(), 0.2);
  ASSERT_EQ(labelled.world.classCounts().size(), 1u);
  EXPECT_EQ(labelled.world.classCounts().begin()->first, 7);
  EXPECT_TRUE(contains(labelled.description, "labelled by " + rules)) << labelled.description;
  EXPECT_GT(own.world.classCounts().count(office::kWall), 0u) << "the default rules label walls";
}

TEST(WorldLoader, MalformedSpecsThrowInvalidArgumentAndUnreadableFilesRuntimeError) {
  WorldSpec spec;
  spec.world = "castle";
  EXPECT_THROW(loadWorld(spec), std::invalid_argument);
  spec.world = "office";
  spec.size = -1.0;
  EXPECT_THROW(loadWorld(spec), std::invalid_argument);
  spec.size = 5.0;  // below makeOffice's 12 m
  EXPECT_THROW(loadWorld(spec), std::invalid_argument);
  spec.size = 0.0;
  spec.resolution = -0.1;
  EXPECT_THROW(loadWorld(spec), std::invalid_argument);

  spec = WorldSpec();
  spec.world = "/nonexistent/world.bt";
  EXPECT_THROW(loadWorld(spec), std::runtime_error);
  spec.world = kBuilding;
  spec.class_rules = "/nonexistent/rules.txt";
  EXPECT_THROW(loadWorld(spec), std::runtime_error);
}

}  // namespace
}  // namespace sim
}  // namespace roam
