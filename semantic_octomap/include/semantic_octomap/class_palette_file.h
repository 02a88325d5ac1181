#ifndef SEMANTIC_OCTOMAP_CLASS_PALETTE_FILE_H
#define SEMANTIC_OCTOMAP_CLASS_PALETTE_FILE_H

#include <string>

#include "semantic_octomap/class_palette.h"

namespace roam {

/// Reads a palette file (config/classes_*.yaml: `classes:` a list of {id, name,
/// colour: [r, g, b]}; colour optional, black) without ROS, for command-line tools.
/// The nodelets read the same lists from parameters (ros/mapping_params.h).
/// Throws std::runtime_error naming the file and the bad entry.
ClassPalette readClassPaletteFile(const std::string& path);

}  // namespace roam

#endif
