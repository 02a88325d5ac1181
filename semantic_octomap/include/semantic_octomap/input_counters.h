#ifndef SEMANTIC_OCTOMAP_INPUT_COUNTERS_H
#define SEMANTIC_OCTOMAP_INPUT_COUNTERS_H

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace roam {

/// What a node reports about its inputs (issue 11): one status for /diagnostics.
struct InputStatus {
  bool warn = false;    ///< something was dropped within the recent window
  std::string message;  ///< one line for a person
  /// "accepted <input>" and "dropped <input>: <reason>" with their counts, sorted by key.
  std::vector<std::pair<std::string, uint64_t>> values;
};

/// Counts a node's accepted and dropped inputs, the drops keyed by (input, reason).
/// Counts only grow (no reset), so a monitor sees every drop however rarely it looks.
/// Times are seconds on any monotonic clock, passed in so that tests need no clock.
class InputCounters {
 public:
  /// Reasons kept apart per input; further distinct reasons count under "other", so
  /// that messages naming numbers (sizes, offsets) cannot grow the status without bound.
  static constexpr size_t kMaxReasonsPerInput = 16;

  /// `recent_s`: how long after a drop the status stays WARN.
  explicit InputCounters(double recent_s = 5.0) : recent_s_(recent_s) {}

  void accepted(const std::string& input, uint64_t n = 1);
  /// Counts `n` items of `input` dropped for `reason` at time `now_s`. Numbers in the
  /// reason become '#' (see reasonKey), so one reason is one counter whatever the sizes.
  void dropped(const std::string& input, const std::string& reason, double now_s, uint64_t n = 1);

  uint64_t acceptedCount(const std::string& input) const;
  uint64_t droppedCount(const std::string& input, const std::string& reason) const;
  uint64_t droppedTotal() const { return dropped_total_; }

  InputStatus status(double now_s) const;

  /// `reason` with every run of digits replaced by '#': "label image is 80x60" ->
  /// "label image is #x#", so that exception texts can serve as reasons.
  static std::string reasonKey(const std::string& reason);

 private:
  double recent_s_;
  std::map<std::string, uint64_t> accepted_;
  std::map<std::string, std::map<std::string, uint64_t>> dropped_;  ///< input -> reason -> count
  uint64_t dropped_total_ = 0;
  bool any_drop_ = false;
  double last_drop_s_ = 0.0;
};

}  // namespace roam

#endif
