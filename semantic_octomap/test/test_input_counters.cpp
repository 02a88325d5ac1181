// InputCounters: what every nodelet reports on /diagnostics about its inputs (issue 11).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "semantic_octomap/input_counters.h"

namespace roam {
namespace {

uint64_t valueOf(const InputStatus& s, const std::string& key) {
  const auto it = std::find_if(s.values.begin(), s.values.end(), [&](const auto& v) { return v.first == key; });
  EXPECT_NE(it, s.values.end()) << "no value '" << key << "'";
  return it == s.values.end() ? 0 : it->second;
}

TEST(InputCounters, CountsAcceptedAndDroppedPerInputAndReason) {
  InputCounters c;
  c.accepted("cloud");
  c.accepted("cloud", 2);
  c.dropped("cloud", "no label field", 10.0);
  c.dropped("cloud", "no label field", 10.5);
  c.dropped("cloud", "unknown frame", 11.0);
  c.dropped("cloud points", "non-finite", 11.0, 40);
  EXPECT_EQ(c.acceptedCount("cloud"), 3u);
  EXPECT_EQ(c.acceptedCount("images"), 0u);
  EXPECT_EQ(c.droppedCount("cloud", "no label field"), 2u);
  EXPECT_EQ(c.droppedCount("cloud", "unknown frame"), 1u);
  EXPECT_EQ(c.droppedCount("cloud points", "non-finite"), 40u);
  EXPECT_EQ(c.droppedCount("cloud", "non-finite"), 0u);
  EXPECT_EQ(c.droppedTotal(), 43u);
}

TEST(InputCounters, StatusHasOneSortedValuePerCounter) {
  InputCounters c;
  c.accepted("images");
  c.dropped("images", "size mismatch", 1.0);
  c.dropped("cloud", "nan points", 1.0, 3);
  const InputStatus s = c.status(1.0);
  ASSERT_EQ(s.values.size(), 3u);
  EXPECT_EQ(s.values[0].first, "accepted images");
  EXPECT_EQ(s.values[1].first, "dropped cloud: nan points");
  EXPECT_EQ(s.values[2].first, "dropped images: size mismatch");
  EXPECT_EQ(valueOf(s, "accepted images"), 1u);
  EXPECT_EQ(valueOf(s, "dropped cloud: nan points"), 3u);
  EXPECT_EQ(valueOf(s, "dropped images: size mismatch"), 1u);
}

TEST(InputCounters, WarnsWhileDropsAreRecentAndNeverForgetsThem) {
  InputCounters c(5.0);
  c.accepted("cmd_vel");
  EXPECT_FALSE(c.status(0.0).warn);
  EXPECT_EQ(c.status(0.0).message, "no input dropped");
  c.dropped("cmd_vel", "not finite", 100.0);
  EXPECT_TRUE(c.status(100.0).warn);
  EXPECT_TRUE(c.status(104.9).warn);
  const InputStatus later = c.status(105.1);
  EXPECT_FALSE(later.warn);
  EXPECT_EQ(valueOf(later, "dropped cmd_vel: not finite"), 1u) << "counts are not reset when the warning ends";
  EXPECT_NE(later.message.find("1 inputs dropped"), std::string::npos) << later.message;
  // A drop stamped earlier than the last one (a clock that jumped back) keeps the warning.
  c.dropped("cmd_vel", "not finite", 200.0);
  c.dropped("cmd_vel", "not finite", 150.0);
  EXPECT_TRUE(c.status(204.0).warn);
  EXPECT_EQ(c.droppedCount("cmd_vel", "not finite"), 3u);
}

TEST(InputCounters, NumbersInReasonsDoNotMakeNewCounters) {
  EXPECT_EQ(InputCounters::reasonKey("label image is 80x60 but the camera is 160x120"),
            "label image is #x# but the camera is #x#");
  EXPECT_EQ(InputCounters::reasonKey("unknown frame"), "unknown frame");
  InputCounters c;
  c.dropped("images", "step 10 is below 20", 0.0);
  c.dropped("images", "step 3 is below 4", 0.0);
  EXPECT_EQ(c.droppedCount("images", "step # is below #"), 2u);
  EXPECT_EQ(c.droppedCount("images", "step 7 is below 8"), 2u) << "a lookup uses the same key";
  EXPECT_EQ(c.status(0.0).values.size(), 1u);
}

TEST(InputCounters, TooManyDistinctReasonsCountAsOther) {
  InputCounters c;
  const size_t n = InputCounters::kMaxReasonsPerInput + 5;
  std::vector<std::string> reasons;
  for (size_t i = 0; i < n; ++i) reasons.push_back("reason " + std::string(1, static_cast<char>('a' + i)));
  for (const std::string& r : reasons) c.dropped("cloud", r, 0.0);
  c.dropped("cloud", reasons[0], 0.0);  // a reason already kept stays apart
  EXPECT_EQ(c.droppedCount("cloud", "other"), 5u);
  EXPECT_EQ(c.droppedCount("cloud", reasons[0]), 2u);
  EXPECT_EQ(c.status(0.0).values.size(), InputCounters::kMaxReasonsPerInput + 1);
  EXPECT_EQ(c.droppedTotal(), n + 1);
  c.dropped("images", "bad encoding", 0.0);  // the bound is per input
  EXPECT_EQ(c.droppedCount("images", "bad encoding"), 1u);
}

}  // namespace
}  // namespace roam
