#ifndef SSMI_PLANNER_TOOLS_STREET_DRIVE_H
#define SSMI_PLANNER_TOOLS_STREET_DRIVE_H

// The simulated drive the planner benchmarks map: down the street of
// semantic_octomap/tools/synthetic_scene.h, 640x480 labelled frames with range and
// label noise (0.1 m, 5%) and 10 m range, frame i at (0.5 i, 0, 1.5) looking along
// yaw 0.4 sin(0.7 i), inserted in fast mode.

#include <Eigen/Geometry>

#include <memory>
#include <random>

#include "semantic_octomap/labelled_cloud_integrator.h"
#include "tools/synthetic_scene.h"

namespace roam {
namespace synthetic {

class StreetDrive {
 public:
  static constexpr double kMaxRange = 10.0;

  explicit StreetDrive(double resolution);

  SemanticOcTree& tree() { return *tree_; }
  int frames() const { return frame_; }
  /// The camera of frame i.
  static CameraPose pose(int i);
  /// Renders and inserts the next frame; returns the box that holds its sensor
  /// origin and every point it inserted (all it can have changed in the map).
  Eigen::AlignedBox3d next();

 private:
  std::unique_ptr<SemanticOcTree> tree_;
  Scene scene_;
  Intrinsics camera_;
  RenderOptions render_;
  std::mt19937 rng_{11};
  LabelledCloudIntegrator integrator_{InsertionOptions{InsertionMode::kFast, kMaxRange}};
  int frame_ = 0;
};

}  // namespace synthetic
}  // namespace roam

#endif
