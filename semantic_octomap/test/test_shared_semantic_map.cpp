#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "semantic_octomap/shared_semantic_map.h"
#include "test_helpers.h"

namespace roam {
namespace {

std::shared_ptr<SharedSemanticMap> makeMap() {
  return std::make_shared<SharedSemanticMap>(std::make_unique<SemanticOcTree>(test::makeOptions(3, 2)));
}

TEST(SharedSemanticMap, WritesCountVersionsAndReadsSeeThem) {
  auto map = makeMap();
  EXPECT_EQ(map->version(), 0u);
  map->write([](SemanticOcTree& tree) { test::fillRandomScene(tree, 3); });
  EXPECT_EQ(map->version(), 1u);
  const size_t leaves = map->read([](const SemanticOcTree& tree) { return tree.getNumLeafNodes(); });
  EXPECT_GT(leaves, 0u);
  EXPECT_EQ(map->version(), 1u);  // reading is not a change
}

TEST(SharedSemanticMap, AWriterWaitsForReadersToFinish) {
  auto map = makeMap();
  std::atomic<bool> reading{false}, release{false}, written{false};
  std::thread reader([&] {
    map->read([&](const SemanticOcTree&) {
      reading = true;
      while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return 0;
    });
  });
  while (!reading) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::thread writer([&] {
    map->write([&](SemanticOcTree& tree) { test::fillRandomScene(tree, 5, 1); });
    written = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(written) << "the writer changed the tree while a reader held it";
  release = true;
  reader.join();
  writer.join();
  EXPECT_TRUE(written);
}

TEST(SharedSemanticMap, ConcurrentReadersSeeWholeBatches) {
  // Each write inserts a batch and then clears it again, so a reader that ever sees a
  // non-empty tree has looked at a write in progress.
  auto map = makeMap();
  std::atomic<bool> stop{false};
  std::atomic<int> torn{0}, reads{0};
  std::vector<std::thread> readers;
  for (int i = 0; i < 3; ++i)
    readers.emplace_back([&] {
      while (!stop) {
        if (map->read([](const SemanticOcTree& tree) { return tree.size(); }) != 0) ++torn;
        ++reads;
      }
    });
  for (int i = 0; i < 50; ++i)
    map->write([i](SemanticOcTree& tree) {
      test::fillRandomScene(tree, static_cast<unsigned>(i), 1);
      tree.clear();
    });
  stop = true;
  for (std::thread& t : readers) t.join();
  EXPECT_EQ(torn, 0);
  EXPECT_GT(reads, 0);
  EXPECT_EQ(map->version(), 50u);
}

TEST(SharedMapDirectory, FindsOfferedMapsAndKeepsNewerOffers) {
  SharedMapDirectory& directory = SharedMapDirectory::instance();
  EXPECT_EQ(directory.find("/test/none"), nullptr);
  auto first = makeMap(), second = makeMap();
  directory.offer("/test/map", first);
  EXPECT_EQ(directory.find("/test/map"), first);
  directory.offer("/test/map", second);  // a restarted mapper
  directory.withdraw("/test/map", first.get());  // the old one leaving must not remove the new one
  EXPECT_EQ(directory.find("/test/map"), second);
  directory.withdraw("/test/map", second.get());
  EXPECT_EQ(directory.find("/test/map"), nullptr);
  EXPECT_THROW(directory.offer("", first), std::invalid_argument);
  EXPECT_THROW(directory.offer("/test/map", nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace roam
