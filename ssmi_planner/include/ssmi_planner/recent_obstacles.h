#ifndef SSMI_PLANNER_RECENT_OBSTACLES_H
#define SSMI_PLANNER_RECENT_OBSTACLES_H

#include <Eigen/Core>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace roam {

struct RecentObstaclesOptions {
  /// [m] the height band, above the ground under the robot, of what the base would hit:
  /// points at or below min_z are the ground, points above max_z pass overhead. Lower
  /// obstacles are left to the map: range noise lifts floor points, most of all those a
  /// ray's noise pulls towards the camera, below the lowest rays, where no floor point
  /// outvotes them (with roam/SimRobot's camera, 0.1 m along each ray, min_z 0.15 m
  /// left cells up to 1.9 m from any solid; 0.25 m none farther than 0.35 m,
  /// test_obstacle_layer_office).
  double min_z = 0.25;
  double max_z = 1.2;
  /// [m] points farther (horizontally) from the sensor are left to the map: their range
  /// noise is larger and the robot is not about to touch them.
  double max_range = 3.0;
  /// [m] points nearer the sensor (in 3-D) are left out, as below a depth camera's
  /// minimum range (0.2-0.5 m for the usual ones). Just before the lens the range noise
  /// that pulls a floor point towards it lifts the point into the band: with the
  /// Jackal's camera 0.3 m up, the band begins 0.05 m below the lens.
  double min_range = 0.2;
  /// [s] a cell not seen again for this long is forgotten.
  double lifetime = 20.0;
  /// A cell counts once this many scans voted for it (one stray return does not block a
  /// corridor), each within vote_window of the one before.
  int min_scans = 2;
  /// [s] votes of a cell that does not count yet are forgotten after this: a surface in
  /// view is in every frame, a noise-lifted floor point is a rare event. A standing
  /// robot's such points fall into the same few cells before its camera frame after
  /// frame, where no floor point outvotes them, and over the lifetime two of them met in
  /// one (test_obstacle_layer_office: a cell 1.56 m from any solid before a Jackal
  /// standing 20 s, 1.28 m before a Husky; robot1 of team_multimaster_test stood blocked
  /// at the team's start for 30 s).
  double vote_window = 1.0;
  /// [m] edge of the cells points are kept in (finer than the map, so that a table's edge
  /// or a door jamb stays where it is).
  double cell_size = 0.05;
  /// Throws std::invalid_argument whose message starts with the bad option's name.
  void validate() const;
};

/// What the depth sensor saw in the base's height band in the last seconds, as a local
/// obstacle layer for the follower's motion checks (a costmap's obstacle layer). The
/// map misses thin things a base hits: at 0.2 m voxels, the 5 cm edge of a table top or
/// the last 2 cm of a wall at a door jamb share their voxel with free space that many
/// more rays pass through, so the voxel's occupancy stays low and the projected grid
/// shows the cell free. The end points themselves are where the surface is.
///
/// A scan votes for a cell when more of its points in the cell lie in the band than on
/// the ground below it: where range noise lifts a floor point above min_z among the
/// floor points the camera sees, those outvote it.
class RecentObstacles {
 public:
  explicit RecentObstacles(const RecentObstaclesOptions& options = RecentObstaclesOptions());

  /// Adds one scan: end points (surfaces, not free rays) in the world frame, seen from
  /// `sensor`, by a robot whose ground lies at height ground_z, at time `stamp` [s]; a
  /// scan is one stamp. Non-finite points are skipped; cells older than the lifetime are
  /// forgotten. Returns whether the set of cells that count (obstacles()) changed.
  bool insert(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& sensor, double ground_z, double stamp);
  /// Forgets the cells last seen before now - lifetime; returns whether obstacles() changed.
  bool expire(double now);
  /// The centres (x, y) of the cells that count.
  std::vector<Eigen::Vector2d> obstacles() const;
  std::size_t size() const { return counted_; }
  const RecentObstaclesOptions& options() const { return options_; }

 private:
  struct Cell {
    double last_seen;  ///< stamp of the last scan with a point in the cell
    int scans;         ///< scans with a point in the cell (one count per scan), see vote_window
  };
  static uint64_t key(int32_t ix, int32_t iy) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(ix)) << 32) | static_cast<uint32_t>(iy);
  }

  /// Per cell of one scan: its points in the band and on the ground.
  struct Votes {
    int band = 0, ground = 0;
  };

  RecentObstaclesOptions options_;
  std::unordered_map<uint64_t, Cell> cells_;
  std::unordered_map<uint64_t, Votes> scan_;  ///< insert()'s scratch, kept for its buckets
  std::size_t counted_ = 0;  ///< cells with scans >= min_scans
};

}  // namespace roam

#endif
