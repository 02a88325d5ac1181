// MapCodec: round trips, and corrupt / hostile payloads that must be refused whole.
#include <gtest/gtest.h>

#include <random>

#include "semantic_octomap/byte_io.h"
#include "semantic_octomap/map_codec.h"
#include "test_helpers.h"

namespace roam {
namespace {

std::unique_ptr<SemanticOcTree> sampleTree(unsigned seed, int clouds = 4) {
  auto tree = std::make_unique<SemanticOcTree>(test::makeOptions(5, 3, 0.2));
  test::fillRandomScene(*tree, seed, clouds);
  return tree;
}

std::vector<uint8_t> fingerprint(const SemanticOcTree& tree) {
  return MapCodec::encode(tree, MapEncodeOptions{false, 0, false});
}

class CodecRoundTrip : public ::testing::TestWithParam<bool> {};

TEST_P(CodecRoundTrip, DecodedMapEqualsTheOriginal) {
  const auto tree = sampleTree(4);
  MapEncodeOptions options;
  options.compress = GetParam();
  const std::vector<uint8_t> bytes = MapCodec::encode(*tree, options);
  const MapCodec::Decoded decoded = MapCodec::decode(bytes);
  EXPECT_EQ(decoded.compressed, GetParam());
  EXPECT_FALSE(decoded.delta);
  EXPECT_EQ(decoded.leaves.size(), tree->getNumLeafNodes());
  EXPECT_EQ(decoded.resolution, 0.2);
  EXPECT_EQ(decoded.num_stored_classes, 3);

  SemanticOcTree copy(tree->options());
  MapCodec::apply(decoded, copy);
  EXPECT_TRUE(copy == *tree);
  EXPECT_EQ(copy.size(), tree->size());
  for (auto a = tree->begin_tree(), b = copy.begin_tree(); a != tree->end_tree(); ++a, ++b) ASSERT_TRUE(*a == *b);
  EXPECT_EQ(fingerprint(copy), fingerprint(*tree));
}

INSTANTIATE_TEST_SUITE_P(Compression, CodecRoundTrip, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) { return info.param ? "zstd" : "raw"; });

TEST(MapCodec, CompressionShrinksAndFullMapReplaces) {
  const auto tree = sampleTree(4);
  const auto raw = MapCodec::encode(*tree, MapEncodeOptions{false, 0, false});
  const auto packed = MapCodec::encode(*tree, MapEncodeOptions{true, 3, false});
  EXPECT_LT(packed.size() * 2, raw.size());
  // Applying a full map to a tree with other content leaves only the map.
  auto other = sampleTree(99);
  MapCodec::apply(MapCodec::decode(packed), *other);
  EXPECT_TRUE(*other == *tree);
}

TEST(MapCodec, DeltaOverwritesOnlyItsLeaves) {
  auto base = std::make_unique<SemanticOcTree>(test::makeOptions(5, 3, 0.2));
  const octomap::OcTreeKey a = base->coordToKey(1.0, 1.0, 1.0), b = base->coordToKey(-2.0, 0.5, 0.1);
  base->integrateHit(a, 2);
  SemanticOcTree update(base->options());
  update.integrateHit(b, 4);
  MapEncodeOptions options;
  options.delta = true;
  MapCodec::apply(MapCodec::decode(MapCodec::encode(update, options)), *base);
  EXPECT_EQ(base->search(a)->semantics().mostLikelyClass(), 2);
  EXPECT_EQ(base->search(b)->semantics().mostLikelyClass(), 4);
}

TEST(MapCodec, TruncatedPayloadsThrow) {
  const auto tree = sampleTree(6, 1);
  for (bool compress : {false, true}) {
    const auto bytes = MapCodec::encode(*tree, MapEncodeOptions{compress, 3, false});
    for (size_t cut = 0; cut < bytes.size(); cut += 1 + bytes.size() / 400)
      EXPECT_THROW(MapCodec::decode(bytes.data(), cut, MapDecodeLimits()), std::runtime_error) << "cut " << cut;
  }
}

TEST(MapCodec, RandomByteFlipsNeverCrashOrCorruptTheTarget) {
  const auto source = sampleTree(7, 1);
  const auto target = sampleTree(8, 1);
  const std::vector<uint8_t> before = fingerprint(*target);
  std::mt19937 rng(5);
  int rejected = 0, trials = 0;
  for (bool compress : {false, true}) {
    const auto bytes = MapCodec::encode(*source, MapEncodeOptions{compress, 3, false});
    for (int t = 0; t < 400; ++t, ++trials) {
      std::vector<uint8_t> corrupt = bytes;
      const int flips = 1 + rng() % 3;
      for (int f = 0; f < flips; ++f) corrupt[rng() % corrupt.size()] ^= static_cast<uint8_t>(1 + rng() % 255);
      try {
        const MapCodec::Decoded decoded = MapCodec::decode(corrupt);
        // A flip that still decodes (e.g. inside a log-odds value) is a valid map.
        SemanticOcTree scratch(source->options());
        MapCodec::apply(decoded, scratch);
        for (auto it = scratch.begin_leafs(); it != scratch.end_leafs(); ++it)
          scratch.validateSemantics(it->semantics(), "leaf");
      } catch (const std::runtime_error&) {
        ++rejected;
      }
    }
  }
  EXPECT_GT(rejected, trials / 4);
  EXPECT_EQ(fingerprint(*target), before);
}

// Patches a little-endian u32 at `offset`.
void patchU32(std::vector<uint8_t>& bytes, size_t offset, uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[offset + i] = static_cast<uint8_t>(value >> (8 * i));
}

TEST(MapCodec, HostileSizesAreRefused) {
  const auto tree = sampleTree(3, 1);
  auto raw = MapCodec::encode(*tree, MapEncodeOptions{false, 0, false});
  // Leaf count far beyond what the payload holds (no huge allocation).
  const size_t leaf_count_offset = 12 + 8 + 1 + 1 + 2 + 2 * 5 + 4;
  auto many = raw;
  patchU32(many, leaf_count_offset, 0xfffffff0u);
  EXPECT_THROW(MapCodec::decode(many), std::runtime_error);
  // Declared body size beyond the decoder's limit: a decompression bomb is refused
  // before inflating anything.
  auto packed = MapCodec::encode(*tree, MapEncodeOptions{true, 3, false});
  MapDecodeLimits small;
  small.max_body_bytes = 1000;
  EXPECT_THROW(MapCodec::decode(packed.data(), packed.size(), small), std::runtime_error);
  auto lying = packed;
  patchU32(lying, 8, 0x0fffffffu);
  EXPECT_THROW(MapCodec::decode(lying), std::runtime_error);
  // Trailing garbage and bad magic.
  auto trailing = raw;
  trailing.push_back(0);
  EXPECT_THROW(MapCodec::decode(trailing), std::runtime_error);
  auto magic = raw;
  magic[0] ^= 0xff;
  EXPECT_THROW(MapCodec::decode(magic), std::runtime_error);
}

TEST(MapCodec, RefusesMapsThatDoNotFitTheTarget) {
  const auto tree = sampleTree(2, 1);
  const MapCodec::Decoded decoded = MapCodec::decode(MapCodec::encode(*tree, MapEncodeOptions()));
  for (const SemanticOcTreeOptions& options :
       {test::makeOptions(5, 3, 0.1), test::makeOptions(6, 3, 0.2), test::makeOptions(5, 2, 0.2)}) {
    SemanticOcTree target(options);
    target.integrateHit(target.coordToKey(0.0, 0.0, 0.0), 1);
    const auto before = fingerprint(target);
    EXPECT_THROW(MapCodec::apply(decoded, target), std::runtime_error);
    EXPECT_EQ(fingerprint(target), before);
  }
}

TEST(MapCodec, InvalidLeavesAreRefused) {
  // Hand-made bodies (f32 values): one leaf at Morton code `start` with a given record.
  const uint64_t centre = uint64_t(7) << 45;  // key (32768, 32768, 32768)
  auto payload = [](uint8_t depth, uint64_t start, uint16_t class_id, float log_odds, float others, uint8_t n,
                    uint8_t flags = 0) {
    std::vector<uint8_t> body;
    ByteWriter w(body);
    w.f64(0.2);
    w.u8(16);
    w.u8(3);
    w.u16(2);
    w.u16(1);
    w.u16(2);
    w.f32(0.0f);
    w.u32(1);
    w.u8(depth);
    for (uint64_t v = start; ; v >>= 7) {
      if (v < 0x80) {
        w.u8(static_cast<uint8_t>(v));
        break;
      }
      w.u8(static_cast<uint8_t>(v | 0x80));
    }
    w.u8(flags);
    if (flags & 1) w.bytes("abc", 3);
    w.u8(n);
    for (int i = 0; i < n; ++i) w.u16(class_id);
    for (int i = 0; i < n; ++i) w.f32(log_odds);
    w.f32(others);
    std::vector<uint8_t> out;
    ByteWriter h(out);
    h.u32(0x4d4f5352);
    h.u16(MapCodec::kVersion);
    h.u8(0);
    h.u8(0);
    h.u32(static_cast<uint32_t>(body.size()));
    out.insert(out.end(), body.begin(), body.end());
    return out;
  };
  const MapCodec::Decoded ok = MapCodec::decode(payload(16, centre, 1, 0.5f, -1.0f, 1, 1));
  ASSERT_EQ(ok.leaves.size(), 1u);
  EXPECT_EQ(ok.leaves[0].key, octomap::OcTreeKey(32768, 32768, 32768));
  EXPECT_EQ(ok.leaves[0].data.colour.g, 'b');
  EXPECT_THROW(MapCodec::decode(payload(16, centre, 7, 0.5f, -1.0f, 1)), std::runtime_error);  // not in palette
  EXPECT_THROW(MapCodec::decode(payload(16, centre, 1, std::nanf(""), -1.0f, 1)), std::runtime_error);
  EXPECT_THROW(MapCodec::decode(payload(16, centre, 1, 0.5f, std::nanf(""), 1)), std::runtime_error);
  EXPECT_THROW(MapCodec::decode(payload(16, centre, 1, 0.5f, -1.0f, 2)), std::runtime_error);  // id twice
  EXPECT_THROW(MapCodec::decode(payload(16, centre, 1, 0.5f, -1.0f, 4)), std::runtime_error);  // n > K_s
  EXPECT_THROW(MapCodec::decode(payload(17, centre, 1, 0.5f, -1.0f, 1)), std::runtime_error);  // depth
  EXPECT_THROW(MapCodec::decode(payload(15, centre + 1, 1, 0.5f, -1.0f, 1)), std::runtime_error);  // unaligned
  EXPECT_THROW(MapCodec::decode(payload(16, uint64_t(1) << 48, 1, 0.5f, -1.0f, 1)), std::runtime_error);  // outside
  EXPECT_THROW(MapCodec::decode(payload(16, centre, 1, 0.5f, -1.0f, 1, 2)), std::runtime_error);  // flags
  const MapCodec::Decoded coarse = MapCodec::decode(payload(15, centre, 1, 0.5f, -1.0f, 1));
  EXPECT_EQ(coarse.leaves[0].key, octomap::OcTreeKey(32769, 32769, 32769)) << "a depth-15 node's key";
  EXPECT_THROW(MapCodec::decode(payload(16, centre, 1, 0.5f, -std::numeric_limits<float>::infinity(), 1)),
               std::runtime_error);  // others empty although class 2 is not stored
}

TEST(MapCodec, QuantisedLogOddsAreWithinHalfAStepAndSmaller) {
  const auto tree = sampleTree(4);
  const auto exact = MapCodec::encode(*tree, MapEncodeOptions());
  MapEncodeOptions options;
  options.log_odds_step = 1.0f / 128.0f;
  const auto packed = MapCodec::encode(*tree, options);
  EXPECT_LT(packed.size(), exact.size());
  const MapCodec::Decoded decoded = MapCodec::decode(packed);
  EXPECT_EQ(decoded.log_odds_step, options.log_odds_step);
  SemanticOcTree copy(tree->options());
  MapCodec::apply(decoded, copy);
  const int K = tree->model().num_classes;
  float worst = 0.0f;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    const SemanticOcTreeNode* n = copy.search(it.getKey());
    ASSERT_NE(n, nullptr);
    worst = std::max(worst, maxLogOddsDifference(n->semantics(), it->semantics(), K));
    EXPECT_EQ(n->colour(), it->colour());
  }
  EXPECT_GT(worst, 0.0f);
  EXPECT_LE(worst, 0.5f / 128.0f + 1e-6f);
  MapEncodeOptions bad;
  bad.log_odds_step = -0.1f;
  EXPECT_THROW(MapCodec::encode(*tree, bad), std::invalid_argument);
  bad.log_odds_step = std::nanf("");
  EXPECT_THROW(MapCodec::encode(*tree, bad), std::invalid_argument);
}

/// Every finest voxel the two trees know has the same node data: each leaf of one is
/// looked up in the other (a coarse leaf against the finer leaves inside it and back).
void expectSameVoxels(const SemanticOcTree& a, const SemanticOcTree& b) {
  for (const SemanticOcTree* t : {&a, &b}) {
    const SemanticOcTree& other = t == &a ? b : a;
    for (auto it = t->begin_leafs(), end = t->end_leafs(); it != end; ++it) {
      const SemanticOcTreeNode* n = other.search(it.getKey());
      ASSERT_NE(n, nullptr) << "a leaf the other map does not know";
      ASSERT_FALSE(other.nodeHasChildren(n) && it.getDepth() < 16) << "other map is finer: compared the other way";
      ASSERT_TRUE(*n == *it);
    }
  }
}

/// A sender's map growing by a few clouds per step.
struct GrowingMap {
  std::unique_ptr<SemanticOcTree> tree = std::make_unique<SemanticOcTree>(test::makeOptions(5, 3, 0.2));
  unsigned seed = 40;
  void grow() { test::fillRandomScene(*tree, seed++, 2); }
};

TEST(MapCodecDelta, FullFirstThenDeltasReconstructTheSendersMapExactly) {
  GrowingMap sender;
  SemanticOcTree reference(sender.tree->options()), receiver(sender.tree->options());
  for (int step = 0; step < 5; ++step) {
    sender.grow();
    const std::vector<uint8_t> payload = MapCodec::encodeDelta(*sender.tree, reference, MapDeltaOptions(), MapEncodeOptions());
    const MapCodec::Decoded decoded = MapCodec::decode(payload);
    EXPECT_EQ(decoded.delta, step > 0) << "step " << step;
    EXPECT_EQ(MapCodec::isDelta(payload), step > 0);
    if (step == 0) {
      EXPECT_EQ(decoded.leaves.size(), sender.tree->getNumLeafNodes());
    } else {
      EXPECT_LT(decoded.leaves.size(), sender.tree->getNumLeafNodes()) << "step " << step;
    }
    MapCodec::apply(decoded, receiver);
    expectSameVoxels(receiver, *sender.tree);
    // The reference the sender keeps is exactly the receiver's tree.
    EXPECT_EQ(fingerprint(reference), fingerprint(receiver));
  }
  // Nothing changed: an empty delta.
  const MapCodec::Decoded idle =
      MapCodec::decode(MapCodec::encodeDelta(*sender.tree, reference, MapDeltaOptions(), MapEncodeOptions()));
  EXPECT_TRUE(idle.delta);
  EXPECT_EQ(idle.leaves.size(), 0u);
}

TEST(MapCodecDelta, SmallChangesWaitUntilTheyExceedTheThreshold) {
  GrowingMap sender;
  SemanticOcTree reference(sender.tree->options()), receiver(sender.tree->options()),
      exact_reference(sender.tree->options());
  const int K = sender.tree->model().num_classes;
  MapDeltaOptions coarse;
  coarse.min_change = 0.5f;
  size_t coarse_leaves = 0, exact_leaves = 0;
  for (int step = 0; step < 4; ++step) {
    sender.grow();
    const MapCodec::Decoded d = MapCodec::decode(MapCodec::encodeDelta(*sender.tree, reference, coarse, MapEncodeOptions()));
    MapCodec::apply(d, receiver);
    const MapCodec::Decoded e =
        MapCodec::decode(MapCodec::encodeDelta(*sender.tree, exact_reference, MapDeltaOptions(), MapEncodeOptions()));
    if (step > 0) {
      coarse_leaves += d.leaves.size();
      exact_leaves += e.leaves.size();
    }
    // Every voxel of the receiver is within the threshold of the sender's.
    float worst = 0.0f;
    for (auto it = sender.tree->begin_leafs(), end = sender.tree->end_leafs(); it != end; ++it) {
      const SemanticOcTreeNode* n = receiver.search(it.getKey());
      ASSERT_NE(n, nullptr);
      worst = std::max(worst, maxLogOddsDifference(n->semantics(), it->semantics(), K));
    }
    EXPECT_LE(worst, coarse.min_change) << "step " << step;
  }
  EXPECT_LT(coarse_leaves, exact_leaves);
}

TEST(MapCodecDelta, QuantisedDeltasKeepTheReferenceEqualToTheReceiver) {
  // The reference holds what the receiver decoded (quantised), so the sender's next
  // delta is measured against what the receiver really has, and with min_change above
  // the step an unchanged map gives an empty delta.
  GrowingMap sender;
  const int K = sender.tree->model().num_classes;
  SemanticOcTree reference(sender.tree->options()), receiver(sender.tree->options());
  MapDeltaOptions delta{0.01f};
  MapEncodeOptions options;
  options.log_odds_step = 1.0f / 128.0f;
  for (int step = 0; step < 4; ++step) {
    sender.grow();
    MapCodec::apply(MapCodec::decode(MapCodec::encodeDelta(*sender.tree, reference, delta, options)), receiver);
    EXPECT_EQ(fingerprint(reference), fingerprint(receiver)) << "step " << step;
    float worst = 0.0f;
    for (auto it = sender.tree->begin_leafs(), end = sender.tree->end_leafs(); it != end; ++it) {
      const SemanticOcTreeNode* n = receiver.search(it.getKey());
      ASSERT_NE(n, nullptr);
      worst = std::max(worst, maxLogOddsDifference(n->semantics(), it->semantics(), K));
    }
    EXPECT_LE(worst, delta.min_change) << "step " << step;
  }
  const MapCodec::Decoded idle = MapCodec::decode(MapCodec::encodeDelta(*sender.tree, reference, delta, options));
  EXPECT_EQ(idle.leaves.size(), 0u);
}

TEST(MapCodecDelta, MapThatLostARegionIsSentInFull) {
  GrowingMap sender;
  SemanticOcTree reference(sender.tree->options()), receiver(sender.tree->options());
  sender.grow();
  MapCodec::apply(MapCodec::decode(MapCodec::encodeDelta(*sender.tree, reference, MapDeltaOptions(), MapEncodeOptions())),
                  receiver);
  sender.tree->clear();
  sender.tree->integrateHit(sender.tree->coordToKey(0.5, 0.5, 0.5), 2);
  const MapCodec::Decoded d =
      MapCodec::decode(MapCodec::encodeDelta(*sender.tree, reference, MapDeltaOptions(), MapEncodeOptions()));
  EXPECT_FALSE(d.delta);
  EXPECT_EQ(d.leaves.size(), 1u);
  MapCodec::apply(d, receiver);
  EXPECT_TRUE(receiver == *sender.tree);

  SemanticOcTree other(test::makeOptions(4, 3, 0.2));
  EXPECT_THROW(MapCodec::encodeDelta(*sender.tree, other, MapDeltaOptions(), MapEncodeOptions()), std::invalid_argument);
}

}  // namespace
}  // namespace roam
