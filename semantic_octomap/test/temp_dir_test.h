#ifndef SEMANTIC_OCTOMAP_TEST_TEMP_DIR_TEST_H
#define SEMANTIC_OCTOMAP_TEST_TEMP_DIR_TEST_H

// A GTest fixture owning a fresh directory under /tmp (dir_), removed with everything
// in it after each test. GTest only, so tests of any component can include it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace roam {
namespace test {

class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/roam_test_XXXXXX";
    ASSERT_NE(::mkdtemp(name), nullptr);
    dir_ = name;
  }
  void TearDown() override { ASSERT_EQ(std::system(("rm -rf '" + dir_ + "'").c_str()), 0); }
  std::string dir_;
};

}  // namespace test
}  // namespace roam

#endif
