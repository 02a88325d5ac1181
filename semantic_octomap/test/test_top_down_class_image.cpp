// The top view of a semantic map (render_topdown): exact pixel colours of a small tree
// with known classes, north up, unknown grey, free white, the height cut; palette files;
// corrupt and other-class map files refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "semantic_octomap/class_palette_file.h"
#include "semantic_octomap/map_file.h"
#include "semantic_octomap/top_down_class_image.h"
#include "temp_dir_test.h"
#include "test_helpers.h"

namespace roam {
namespace {

constexpr double kRes = 0.2;

/// A 0.8 m x 0.8 m patch at 0.2 m (4 x 4 columns, centres 0.1, 0.3, 0.5, 0.7):
///   (0.1, 0.1): class 1 at z 0.1 under class 2 at z 0.5      -> 2 (the highest)
///   (0.3, 0.1): class 1 at z 0.1 under class 3 at z 2.5      -> 1 (3 is above the 2 m cut)
///   (0.5, 0.1): only misses (z 0.1 and 0.3)                  -> free
///   (0.7, 0.7): class 3 at z 0.3                             -> 3, the top-right pixel
///   (0.1, 0.7): a miss at z 2.3 only (above the cut)         -> unknown: nothing below it known
/// every other column unknown.
std::unique_ptr<SemanticOcTree> patch() {
  auto tree = std::make_unique<SemanticOcTree>(test::makeOptions(3, 3, kRes));
  const auto hit = [&](double x, double y, double z, uint16_t c) { tree->integrateHit(tree->coordToKey(x, y, z), c); };
  const auto miss = [&](double x, double y, double z) { tree->integrateMiss(tree->coordToKey(x, y, z)); };
  hit(0.1, 0.1, 0.1, 1);
  hit(0.1, 0.1, 0.5, 2);
  hit(0.3, 0.1, 0.1, 1);
  hit(0.3, 0.1, 2.5, 3);
  miss(0.5, 0.1, 0.1);
  miss(0.5, 0.1, 0.3);
  hit(0.7, 0.7, 0.3, 3);
  miss(0.1, 0.7, 2.3);
  return tree;
}

TopDownOptions region(double x0, double y0, double x1, double y1) {
  TopDownOptions o;
  o.min_x = x0;
  o.min_y = y0;
  o.max_x = x1;
  o.max_y = y1;
  return o;
}

/// RGB of pixel (col, row), row 0 at the top.
Rgb pixelAt(const TopDownClassImage& image, const ClassPalette& palette, int col, int row) {
  return image.colours(palette).at(static_cast<size_t>(row) * image.width() + col);
}

TEST(TopDownClassImage, HighestOccupiedClassPerColumnNorthUp) {
  const auto tree = patch();
  const ClassPalette& palette = tree->palette();
  const TopDownClassImage image = renderTopDown(*tree, region(0.0, 0.0, 0.8, 0.8));
  ASSERT_EQ(image.width(), 4);
  ASSERT_EQ(image.height(), 4);
  EXPECT_DOUBLE_EQ(image.pixel(), kRes);
  // Row 3 is y in [0, 0.2) (the bottom), row 0 y in [0.6, 0.8) (the top).
  EXPECT_EQ(pixelAt(image, palette, 0, 3), palette.colourOf(2));
  EXPECT_EQ(pixelAt(image, palette, 1, 3), palette.colourOf(1));
  EXPECT_EQ(pixelAt(image, palette, 2, 3), kTopDownFreeColour);
  EXPECT_EQ(pixelAt(image, palette, 3, 0), palette.colourOf(3));  // +x, +y: top right
  EXPECT_EQ(pixelAt(image, palette, 0, 0), kTopDownUnknownColour);
  EXPECT_EQ(image.at(0, 3).state, TopDownCell::State::kOccupied);
  EXPECT_NEAR(image.at(0, 3).top_z, 0.5, 1e-6);
  EXPECT_EQ(image.at(1, 3).class_id, 1);
  EXPECT_EQ(image.stateCounts(), (std::vector<size_t>{12, 1, 3}));  // unknown, free, occupied
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      const bool known = (row == 3 && col < 3) || (row == 0 && col == 3);
      if (!known) {
        EXPECT_EQ(pixelAt(image, palette, col, row), kTopDownUnknownColour) << col << ", " << row;
      }
    }
}

TEST(TopDownClassImage, HeightCutAndDefaultRegion) {
  const auto tree = patch();
  TopDownOptions all;
  all.max_height = std::numeric_limits<double>::infinity();
  // Default region: the known leaves, x and y in [0, 0.8].
  const TopDownClassImage image = renderTopDown(*tree, all);
  ASSERT_EQ(image.width(), 4);
  ASSERT_EQ(image.height(), 4);
  EXPECT_NEAR(image.minX(), 0.0, 1e-9);
  EXPECT_NEAR(image.minY(), 0.0, 1e-9);
  EXPECT_EQ(image.at(1, 3).class_id, 3);                               // the voxel at 2.5 m now on top
  EXPECT_EQ(image.at(0, 0).state, TopDownCell::State::kFree);          // the miss at 2.3 m counts
}

TEST(TopDownClassImage, PixelsLargerAndSmallerThanVoxels) {
  const auto tree = patch();
  TopDownOptions coarse = region(0.0, 0.0, 0.8, 0.8);
  coarse.pixel = 0.4;  // 2 x 2 pixels, each the highest of 2 x 2 columns
  const TopDownClassImage big = renderTopDown(*tree, coarse);
  ASSERT_EQ(big.width(), 2);
  ASSERT_EQ(big.height(), 2);
  EXPECT_EQ(big.at(0, 1).class_id, 2);  // columns (0.1, 0.1) z 0.5 and (0.3, 0.1) z 0.1
  EXPECT_EQ(big.at(1, 1).state, TopDownCell::State::kFree);
  EXPECT_EQ(big.at(1, 0).class_id, 3);
  EXPECT_EQ(big.at(0, 0).state, TopDownCell::State::kUnknown);

  TopDownOptions fine = region(0.0, 0.0, 0.8, 0.8);
  fine.pixel = 0.1;  // 8 x 8, each voxel column 2 x 2 pixels
  const TopDownClassImage small = renderTopDown(*tree, fine);
  ASSERT_EQ(small.width(), 8);
  for (int row : {0, 1})
    for (int col : {6, 7}) EXPECT_EQ(small.at(col, row).class_id, 3);
  EXPECT_EQ(small.at(5, 0).state, TopDownCell::State::kUnknown);
}

TEST(TopDownClassImage, ClassMissingFromThePaletteIsAnError) {
  const auto tree = patch();
  const TopDownClassImage image = renderTopDown(*tree, region(0.0, 0.0, 0.8, 0.8));
  EXPECT_THROW(image.colours(test::makePalette(2)), std::invalid_argument);  // class 3 missing
  EXPECT_THROW(renderTopDown(SemanticOcTree(test::makeOptions(3, 3)), TopDownOptions()), std::invalid_argument);
  EXPECT_THROW(renderTopDown(*tree, region(0.0, 0.0, 0.8, std::nan(""))), std::invalid_argument);
  EXPECT_THROW(renderTopDown(*tree, region(1.0, 0.0, 0.8, 0.8)), std::invalid_argument);
}

/// Files in a fresh directory under /tmp, removed at the end.
class TopDownFileTest : public test::TempDirTest {
 protected:
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ + "/" + name) << text; }
  /// The message of the std::runtime_error `f` throws ("" if none).
  template <typename F>
  static std::string errorOf(F&& f) {
    try {
      f();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(TopDownFileTest, SavedMapRendersAsTheTree) {
  const auto tree = patch();
  saveMapFile(*tree, dir_ + "/patch.ot");
  const TopDownClassImage image = renderMapFileTopDown(dir_ + "/patch.ot", tree->palette(), region(0, 0, 0.8, 0.8));
  EXPECT_EQ(image.colours(tree->palette()), renderTopDown(*tree, region(0, 0, 0.8, 0.8)).colours(tree->palette()));
}

TEST_F(TopDownFileTest, MissingCorruptAndOtherClassFilesAreRefused) {
  const auto tree = patch();
  const ClassPalette& palette = tree->palette();
  const std::string missing = errorOf([&] { renderMapFileTopDown(dir_ + "/none.ot", palette, TopDownOptions()); });
  EXPECT_NE(missing.find(dir_ + "/none.ot"), std::string::npos) << missing;

  write("corrupt.ot", "# Octomap OcTree file\nid SemanticOcTree\nsize 7\nres 0.2\ndata\ngarbage");
  const std::string corrupt = errorOf([&] { renderMapFileTopDown(dir_ + "/corrupt.ot", palette, TopDownOptions()); });
  EXPECT_NE(corrupt.find(dir_ + "/corrupt.ot"), std::string::npos) << corrupt;

  saveMapFile(*tree, dir_ + "/patch.ot");
  const std::string fewer = errorOf([&] { renderMapFileTopDown(dir_ + "/patch.ot", test::makePalette(2), TopDownOptions()); });
  EXPECT_NE(fewer.find("class 3 (c3) is not in the given palette"), std::string::npos) << fewer;
  ClassPalette renamed({{1, "c1", {}}, {2, "c2", {}}, {3, "door", {}}});
  const std::string other = errorOf([&] { renderMapFileTopDown(dir_ + "/patch.ot", renamed, TopDownOptions()); });
  EXPECT_NE(other.find("class 3 is c3 in the map but door"), std::string::npos) << other;
}

TEST_F(TopDownFileTest, PaletteFiles) {
  const ClassPalette office = readClassPaletteFile(ROAM_CONFIG_DIR "/classes_office.yaml");
  ASSERT_EQ(office.size(), 7);
  EXPECT_EQ(office.at(0).name, "floor");
  EXPECT_EQ(office.colourOf(1), (Rgb{140, 120, 100}));
  EXPECT_EQ(office.colourOf(7), (Rgb{60, 170, 80}));
  EXPECT_EQ(readClassPaletteFile(ROAM_CONFIG_DIR "/classes_village.yaml").at(8).name, "bleachers");

  EXPECT_NE(errorOf([&] { readClassPaletteFile(dir_ + "/none.yaml"); }).find("cannot be read"), std::string::npos);
  write("bad.yaml", "classes: [unclosed\n");
  EXPECT_NE(errorOf([&] { readClassPaletteFile(dir_ + "/bad.yaml"); }).find("not valid YAML"), std::string::npos);
  write("zero.yaml", "classes:\n  - {id: 0, name: free}\n");
  EXPECT_NE(errorOf([&] { readClassPaletteFile(dir_ + "/zero.yaml"); }).find("classes[0].id"), std::string::npos);
  write("twice.yaml", "classes:\n  - {id: 1, name: a}\n  - {id: 1, name: b}\n");
  EXPECT_NE(errorOf([&] { readClassPaletteFile(dir_ + "/twice.yaml"); }).find("listed twice"), std::string::npos);
  write("colour.yaml", "classes:\n  - {id: 1, name: a, colour: [1, 2, 300]}\n");
  EXPECT_NE(errorOf([&] { readClassPaletteFile(dir_ + "/colour.yaml"); }).find("colour"), std::string::npos);
  write("none.yaml", "traversable_classes: [1]\n");
  EXPECT_NE(errorOf([&] { readClassPaletteFile(dir_ + "/none.yaml"); }).find("expected `classes:`"), std::string::npos);
}

}  // namespace
}  // namespace roam
