#include "semantic_octomap/class_palette_file.h"

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <vector>

namespace roam {

namespace {

int intIn(const YAML::Node& node, int lo, int hi, const std::string& what) {
  int value = 0;
  try {
    value = node.as<int>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(what + ": expected an integer");
  }
  if (value < lo || value > hi)
    throw std::runtime_error(what + ": " + std::to_string(value) + " is outside " + std::to_string(lo) + ".." +
                             std::to_string(hi));
  return value;
}

}  // namespace

ClassPalette readClassPaletteFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error("palette file " + path + ": cannot be read");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("palette file " + path + ": not valid YAML: " + e.what());
  }
  const std::string where = "palette file " + path;
  if (!root.IsMap() || !root["classes"] || !root["classes"].IsSequence() || root["classes"].size() == 0)
    throw std::runtime_error(where + ": expected `classes:`, a non-empty list of {id, name, colour: [r, g, b]}");
  std::vector<SemanticClass> classes;
  const YAML::Node list = root["classes"];
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    const std::string at = where + ": classes[" + std::to_string(i) + "]";
    if (!entry.IsMap() || !entry["id"] || !entry["name"] || !entry["name"].IsScalar())
      throw std::runtime_error(at + ": expected {id: int, name: string, colour: [r, g, b]}");
    SemanticClass c;
    c.id = static_cast<uint16_t>(intIn(entry["id"], 1, 65535, at + ".id"));
    c.name = entry["name"].as<std::string>();
    if (const YAML::Node rgb = entry["colour"]) {
      if (!rgb.IsSequence() || rgb.size() != 3) throw std::runtime_error(at + ".colour: expected [r, g, b]");
      uint8_t* channel[3] = {&c.colour.r, &c.colour.g, &c.colour.b};
      for (size_t k = 0; k < 3; ++k) *channel[k] = static_cast<uint8_t>(intIn(rgb[k], 0, 255, at + ".colour"));
    }
    classes.push_back(c);
  }
  try {
    return ClassPalette(classes);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
}

}  // namespace roam
