#ifndef ROAM_SIM_SIM_CLASSES_H
#define ROAM_SIM_SIM_CLASSES_H

#include <cstdint>

namespace roam {
namespace sim {

// The simulator labels its worlds with the same class palettes the mapping uses, so a
// label image needs no translation: these ids must equal those in
// config/classes_village.yaml and config/classes_office.yaml (test_sim_classes checks).
// Id 0 is free space.

/// Outdoor village (config/classes_village.yaml).
namespace village {
constexpr uint16_t kAsphalt = 1;
constexpr uint16_t kDirtRoad = 2;
constexpr uint16_t kGrass = 3;
constexpr uint16_t kBuilding = 4;
constexpr uint16_t kTree = 5;  // trunk and crown
constexpr uint16_t kCar = 6;
constexpr uint16_t kStreetLight = 7;
constexpr uint16_t kFence = 8;
constexpr uint16_t kBleachers = 9;
}  // namespace village

/// Indoor office (config/classes_office.yaml); also the default classes of OctoMap worlds.
namespace office {
constexpr uint16_t kFloor = 1;
constexpr uint16_t kWall = 2;
constexpr uint16_t kCeiling = 3;
constexpr uint16_t kDoor = 4;
constexpr uint16_t kTable = 5;
constexpr uint16_t kChair = 6;
constexpr uint16_t kCabinet = 7;
}  // namespace office

}  // namespace sim
}  // namespace roam

#endif
