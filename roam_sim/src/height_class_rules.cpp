#include "roam_sim/height_class_rules.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace roam {
namespace sim {

namespace {

uint16_t parseClass(const std::string& word) {
  std::size_t used = 0;
  const unsigned long id = std::stoul(word, &used);
  if (used != word.size() || id == 0 || id > 0xFFFF) throw std::invalid_argument("class id must be in 1..65535");
  return static_cast<uint16_t>(id);
}

}  // namespace

HeightClassRules::Height HeightClassRules::parseHeight(const std::string& word) {
  for (const auto& [name, base] : {std::pair<const char*, Height::Base>{"bottom", Height::kBottom}, {"top", Height::kTop}}) {
    const std::string n(name);
    if (word.compare(0, n.size(), n) != 0) continue;
    const std::string rest = word.substr(n.size());
    if (rest.empty()) return {base, 0.0};
    if (rest[0] != '+' && rest[0] != '-') throw std::invalid_argument("expected + or - after " + n);
    std::size_t used = 0;
    const double offset = std::stod(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("bad offset " + rest);
    return {base, offset};
  }
  std::size_t used = 0;
  const double z = std::stod(word, &used);
  if (used != word.size()) throw std::invalid_argument("bad height " + word);
  return {Height::kAbsolute, z};
}

HeightClassRules HeightClassRules::defaults() {
  return parse(
      "band 1 bottom bottom+0.3\n"
      "band 3 top-0.3 top+1\n"
      "default 2\n");
}

HeightClassRules HeightClassRules::parse(const std::string& text) {
  HeightClassRules rules;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  bool has_default = false;
  while (std::getline(lines, line)) {
    ++number;
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty()) continue;
    try {
      if (w[0] == "band" && w.size() == 4) {
        rules.bands_.push_back({parseClass(w[1]), parseHeight(w[2]), parseHeight(w[3])});
      } else if (w[0] == "default" && w.size() == 2 && !has_default) {
        rules.default_class_ = parseClass(w[1]);
        has_default = true;
      } else {
        throw std::invalid_argument("expected 'band <class> <z_lo> <z_hi>' or one 'default <class>'");
      }
    } catch (const std::exception& e) {
      throw std::runtime_error("height class rules, line " + std::to_string(number) + ": " + e.what());
    }
  }
  if (!has_default) throw std::runtime_error("height class rules: missing 'default <class>'");
  return rules;
}

HeightClassRules HeightClassRules::fromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read height class rules " + path);
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str());
}

uint16_t HeightClassRules::classify(double z, double bottom, double top) const {
  for (const Band& b : bands_)
    if (z >= b.lo.resolve(bottom, top) && z < b.hi.resolve(bottom, top)) return b.class_id;
  return default_class_;
}

}  // namespace sim
}  // namespace roam
