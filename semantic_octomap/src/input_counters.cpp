#include "semantic_octomap/input_counters.h"

#include <algorithm>
#include <cctype>

namespace roam {

void InputCounters::accepted(const std::string& input, uint64_t n) { accepted_[input] += n; }

std::string InputCounters::reasonKey(const std::string& reason) {
  std::string key;
  for (const char c : reason) {
    const bool digit = std::isdigit(static_cast<unsigned char>(c)) != 0;
    if (!digit) key += c;
    else if (key.empty() || key.back() != '#') key += '#';
  }
  return key;
}

void InputCounters::dropped(const std::string& input, const std::string& reason, double now_s, uint64_t n) {
  std::map<std::string, uint64_t>& reasons = dropped_[input];
  const std::string key = reasonKey(reason);
  const bool known = reasons.count(key) > 0;
  reasons[known || reasons.size() < kMaxReasonsPerInput ? key : "other"] += n;
  dropped_total_ += n;
  any_drop_ = true;
  last_drop_s_ = std::max(last_drop_s_, now_s);
}

uint64_t InputCounters::acceptedCount(const std::string& input) const {
  const auto it = accepted_.find(input);
  return it == accepted_.end() ? 0 : it->second;
}

uint64_t InputCounters::droppedCount(const std::string& input, const std::string& reason) const {
  const auto it = dropped_.find(input);
  if (it == dropped_.end()) return 0;
  const auto r = it->second.find(reasonKey(reason));
  return r == it->second.end() ? 0 : r->second;
}

InputStatus InputCounters::status(double now_s) const {
  InputStatus s;
  s.warn = any_drop_ && now_s - last_drop_s_ < recent_s_;
  for (const auto& [input, count] : accepted_) s.values.emplace_back("accepted " + input, count);
  for (const auto& [input, reasons] : dropped_)
    for (const auto& [reason, count] : reasons) s.values.emplace_back("dropped " + input + ": " + reason, count);
  std::sort(s.values.begin(), s.values.end());
  s.message = s.warn ? "inputs dropped in the last " + std::to_string(static_cast<int>(recent_s_)) + " s (" +
                           std::to_string(dropped_total_) + " in all)"
                     : any_drop_ ? std::to_string(dropped_total_) + " inputs dropped, none recently"
                                 : "no input dropped";
  return s;
}

}  // namespace roam
