#include "roam_sim/drive_script.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace roam {
namespace sim {

namespace {

/// One straight side of `length` m and a turn of `angle` rad on the spot.
void sideAndTurn(std::vector<DriveSegment>& s, double length, double speed, double angle, double turn_rate) {
  s.push_back({speed, 0.0, length / speed});
  s.push_back({0.0, std::copysign(turn_rate, angle), std::abs(angle) / turn_rate});
}

}  // namespace

DriveScript DriveScript::parse(const std::string& text) {
  std::vector<DriveSegment> segments;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const std::string content = line.substr(0, line.find('#'));
    if (content.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(content);
    DriveSegment s;
    std::string rest;
    if (!(fields >> s.linear >> s.angular >> s.seconds) || (fields >> rest))
      throw std::runtime_error("drive script line " + std::to_string(number) + ": expected 'linear angular seconds', got '" +
                               line + "'");
    if (!std::isfinite(s.linear) || !std::isfinite(s.angular) || !std::isfinite(s.seconds) || !(s.seconds > 0.0))
      throw std::runtime_error("drive script line " + std::to_string(number) +
                               ": velocities must be finite and seconds positive, got '" + line + "'");
    segments.push_back(s);
  }
  if (segments.empty()) throw std::runtime_error("drive script: no segment");
  return DriveScript(std::move(segments));
}

DriveScript DriveScript::fromFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read drive script '" + path + "'");
  std::stringstream text;
  text << file.rdbuf();
  return parse(text.str());
}

DriveScript DriveScript::builtin(const std::string& name) {
  std::vector<DriveSegment> s;
  if (name == "turn_in_place") {
    s.push_back({0.0, 0.6, 2.0 * M_PI / 0.6});
  } else if (name == "square") {
    for (int side = 0; side < 4; ++side) sideAndTurn(s, 1.0, 0.5, M_PI / 2, 1.0);
  } else {
    throw std::invalid_argument("no built-in drive script '" + name + "' (turn_in_place, square)");
  }
  return DriveScript(std::move(s));
}

std::vector<std::string> DriveScript::builtinNames() { return {"turn_in_place", "square"}; }

DriveScript DriveScript::named(const std::string& name_or_path) {
  for (const std::string& name : builtinNames())
    if (name == name_or_path) return builtin(name);
  return fromFile(name_or_path);
}

double DriveScript::duration() const {
  double total = 0.0;
  for (const DriveSegment& s : segments_) total += s.seconds;
  return total;
}

DriveCommand DriveScript::at(double t) const {
  if (t < 0.0) return {};
  t = std::fmod(t, duration());
  for (const DriveSegment& s : segments_) {
    if (t < s.seconds) return {s.linear, s.angular};
    t -= s.seconds;
  }
  // Rounding left t at the very end of the last segment.
  return {segments_.back().linear, segments_.back().angular};
}

}  // namespace sim
}  // namespace roam
