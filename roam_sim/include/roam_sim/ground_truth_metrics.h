#ifndef ROAM_SIM_GROUND_TRUTH_METRICS_H
#define ROAM_SIM_GROUND_TRUTH_METRICS_H

// Ground-truth quality of a semantic map against the simulator's world (issue 5;
// dissertation Fig. 4.8b and Sec. 6.6.2): coverage of the observable volume and of the
// ground, per-class precision / recall of the most likely class, normalised entropy.
// ROS-free; the GroundTruthMetrics nodelet publishes these numbers.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "roam_sim/world.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {
namespace sim {

/// What is evaluated.
struct MetricsOptions {
  /// The evaluated box [min_corner, max_corner] in the world frame.
  Eigen::Vector3d min_corner = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_corner = Eigen::Vector3d::Zero();
  /// The ground band of a column is [min_corner.z, min_corner.z + ground_max_z] [m].
  double ground_max_z = 0.3;
  /// How far [voxels, 0 or 1] a class may be from where the map puts it and still count
  /// (see MapMetrics::classes). 1: a surface that lies on a voxel face (the office's
  /// floor and walls at 0.2 m) is hit in the voxels on both sides of it, depending on the
  /// range noise, and either is right; 0: strictly the voxel whose centre is solid.
  int class_tolerance = 1;
};

/// Scores of one class id over the surface voxels.
struct ClassScores {
  uint16_t class_id = 0;
  std::size_t true_positives = 0;  ///< predicted voxels where the world holds this class
  std::size_t predicted = 0;       ///< known voxels the map holds occupied with this most likely class
  std::size_t actual = 0;          ///< surface voxels of this world class
  std::size_t recalled = 0;        ///< surface voxels of this class the map predicts
  /// true_positives / predicted; 0 when nothing was predicted.
  double precision() const { return predicted ? static_cast<double>(true_positives) / predicted : 0.0; }
  /// recalled / actual; 0 when the class has no surface voxel.
  double recall() const { return actual ? static_cast<double>(recalled) / actual : 0.0; }
};

/// The metrics of one map. Definitions (r = the map's resolution):
///
/// - Grid: the map's voxels (octree keys at full depth) whose centres c lie in the closed
///   box [min_corner, max_corner]; the world is sampled at the centres with classAt().
/// - Surface voxel: the world is solid at c and free at one of the six neighbours
///   c +- r along x, y or z (neighbours may lie outside the box).
/// - Observable voxel: the world is free at c, or c is a surface voxel. Interiors of
///   solids can never be seen and are ignored.
/// - Known voxel: an observable voxel for which map.search(key) finds a node (at any
///   depth, so pruned leaves count for all voxels they cover).
/// - volume_coverage = known_voxels / observable_voxels (0 when nothing is observable).
/// - ground_coverage: over the (x, y) columns of the grid whose ground band (voxel
///   centres with z <= min_corner.z + ground_max_z) holds an observable voxel; such a
///   column is covered when the map knows any voxel of its band (observable or not).
///   covered columns / ground_columns (0 when there is no such column).
/// - classes: for every class id that is actual or predicted somewhere, sorted by id:
///   actual(k) = surface voxels of world class k; predicted(k) = known voxels whose map
///   node is occupied (isNodeOccupied) with semantics().mostLikelyClass() == k (free
///   observable voxels the map holds occupied count as predicted);
///   true_positives(k) = predicted(k) voxels where the world is solid of class k at c
///   or, with class_tolerance 1, at one of the six neighbours c +- r;
///   recalled(k) = surface voxels of world class k that the map predicts as k at their
///   own key or, with class_tolerance 1, at one of the six neighbouring keys.
///   With class_tolerance 0 true_positives and recalled are the same count.
/// - normalised_entropy: computeStatistics(map).normalised_entropy, over the whole map
///   (Sec. 6.6.2), not only the box.
/// - box_entropy: the map entropy of Fig. 4.4 over the box: the mean of cellEntropy (4.12)
///   over the observable voxels, an unknown one at the prior h_0's, divided by the
///   prior's entropy: 1 before anything is known, falling as the box is observed.
struct MapMetrics {
  double volume_coverage = 0.0;
  double ground_coverage = 0.0;
  double normalised_entropy = 0.0;
  double box_entropy = 0.0;
  std::vector<ClassScores> classes;
  std::size_t observable_voxels = 0;
  std::size_t known_voxels = 0;
  std::size_t surface_voxels = 0;
  std::size_t ground_columns = 0;   ///< columns whose ground band holds an observable voxel
  std::size_t covered_columns = 0;  ///< of those, columns where the map knows a band voxel

  /// Scores of a class id, or nullptr when it is neither actual nor predicted.
  const ClassScores* scoresOf(uint16_t class_id) const;
};

/// Evaluates `map` against `world` in the box of `options` (see MapMetrics). Cost: one
/// classAt() and one map.search() per grid voxel. Throws std::invalid_argument when the
/// box is empty (min > max on an axis), not finite, outside the map's key range, or
/// ground_max_z < 0.
MapMetrics evaluateMap(const SemanticOcTree& map, const World& world, const MetricsOptions& options);

}  // namespace sim
}  // namespace roam

#endif
