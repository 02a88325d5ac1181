#ifndef SEMANTIC_OCTOMAP_ROS_MAPPING_PARAMS_H
#define SEMANTIC_OCTOMAP_ROS_MAPPING_PARAMS_H

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "semantic_octomap/grid_projection.h"
#include "semantic_octomap/keyframe_gate.h"
#include "semantic_octomap/labelled_cloud_integrator.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// Everything roam/SemanticMapping reads from its private parameters, with the
/// defaults of the core library and DESIGN §4.
struct MappingParams {
  std::string world_frame = "world";
  std::string robot_id;  ///< default: the node's namespace without slashes
  SemanticOcTreeOptions map;
  InsertionOptions insertion{InsertionMode::kFast, 10.0};
  /// ~keyframe_min_translation [m], ~keyframe_min_rotation [rad]: clouds from a sensor
  /// pose closer than both to the last integrated one are not integrated (0, 0: all are).
  KeyframeGateOptions keyframes;
  GridProjectionOptions projection;
  bool colour_by_height = false;  ///< ~marker_colour: "class" or "height"
  double publish_rate = 1.0;      ///< [Hz]
  double tf_timeout = 0.5;        ///< [s] a cloud waits at most this long for its transform
  bool compress_map = true;
  int queue_size = 5;
  /// Where the map persists across restarts (~map_file; empty: nowhere), and when it is
  /// read and written there (~load_on_start, ~save_on_shutdown, ~autosave_period [s], 0: never).
  std::string map_file;
  bool load_on_start = false;
  bool save_on_shutdown = false;
  double autosave_period = 0.0;
  /// [s] ~trim_heap_period: the manager's freed heap goes back to the system (HeapTrimmer:
  /// big buffers at once, the rest this often), 0: glibc's defaults.
  double trim_heap_period = 5.0;

  /// Reads ~world_frame, ~robot_id, ~resolution, ~num_stored_classes,
  /// ~insertion_mode, ~max_range, ~keyframe_min_translation, ~keyframe_min_rotation, ~sensor_model/{prob_hit, prob_miss,
  /// label_confidence, clamp_min, clamp_max, prior_occupancy}, ~classes, ~traversable_classes,
  /// ~projection_min_z, ~projection_max_z, ~marker_colour, ~publish_rate,
  /// ~tf_timeout, ~compress_map, ~queue_size, ~map_file, ~load_on_start,
  /// ~save_on_shutdown, ~autosave_period, ~trim_heap_period. Throws std::invalid_argument naming the
  /// parameter when one is malformed or out of range.
  static MappingParams fromRos(const ros::NodeHandle& private_nh);
};

/// The map's own parameters: ~resolution, ~num_stored_classes, ~sensor_model/*,
/// ~classes. Shared by the mapper and by every node that rebuilds its map from messages.
/// Throws std::invalid_argument naming the parameter.
SemanticOcTreeOptions mapOptionsFromRos(const ros::NodeHandle& private_nh);

/// ~traversable_classes (ids of `palette`), ~projection_min_z, ~projection_max_z: how the
/// map projects to the 2-D grid (the mapper's projected_map and the planners' grid).
GridProjectionOptions projectionFromRos(const ros::NodeHandle& private_nh, const ClassPalette& palette);

/// What a reader of a robot's map (planner, viewpoint optimiser) knows of it: the topic
/// under which the mapper offers it, ~map_topic (default "semantic_octomap"), and the
/// map's own parameters, read from the private namespace of the mapping nodelet
/// ~mapping_node (default "semantic_mapping", in `nh`): the same YAML configures both.
struct MapperDescription {
  std::string map_topic;
  SemanticOcTreeOptions map_options;
  GridProjectionOptions projection;
};
MapperDescription mapperDescriptionFromRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

/// ~classes: a list of {id: int, name: string, colour: [r, g, b]}.
ClassPalette paletteFromParam(const ros::NodeHandle& private_nh, const std::string& name);

}  // namespace roam

#endif
