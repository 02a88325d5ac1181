#include "semantic_octomap/ros/mapping_params.h"
#include "semantic_octomap/ros/param_checks.h"

#include <ros/this_node.h>

#include <cmath>
#include <stdexcept>

namespace roam {
namespace {

int asInt(XmlRpc::XmlRpcValue& v, const std::string& what) {
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt) badParam(what, "expected an integer");
  return static_cast<int>(v);
}

uint16_t classId(XmlRpc::XmlRpcValue& v, const std::string& what) {
  const int id = asInt(v, what);
  if (id < 1 || id > 65535) badParam(what, "class ids are 1..65535, got " + std::to_string(id));
  return static_cast<uint16_t>(id);
}

std::string defaultRobotId() {
  std::string ns = ros::this_node::getNamespace();
  while (!ns.empty() && ns.front() == '/') ns.erase(ns.begin());
  return ns;
}

}  // namespace

ClassPalette paletteFromParam(const ros::NodeHandle& nh, const std::string& name) {
  XmlRpc::XmlRpcValue list;
  if (!nh.getParam(name, list)) return ClassPalette();
  if (list.getType() != XmlRpc::XmlRpcValue::TypeArray || list.size() == 0)
    badParam(name, "expected a non-empty list of {id, name, colour}");
  std::vector<SemanticClass> classes;
  for (int i = 0; i < list.size(); ++i) {
    XmlRpc::XmlRpcValue& entry = list[i];
    const std::string where = name + "[" + std::to_string(i) + "]";
    if (entry.getType() != XmlRpc::XmlRpcValue::TypeStruct || !entry.hasMember("id") || !entry.hasMember("name"))
      badParam(where, "expected {id: int, name: string, colour: [r, g, b]}");
    SemanticClass c;
    c.id = classId(entry["id"], where + ".id");
    if (entry["name"].getType() != XmlRpc::XmlRpcValue::TypeString) badParam(where + ".name", "expected a string");
    c.name = static_cast<std::string>(entry["name"]);
    if (entry.hasMember("colour")) {
      XmlRpc::XmlRpcValue& rgb = entry["colour"];
      if (rgb.getType() != XmlRpc::XmlRpcValue::TypeArray || rgb.size() != 3) badParam(where + ".colour", "expected [r, g, b]");
      uint8_t* channel[3] = {&c.colour.r, &c.colour.g, &c.colour.b};
      for (int k = 0; k < 3; ++k) {
        const int value = asInt(rgb[k], where + ".colour");
        if (value < 0 || value > 255) badParam(where + ".colour", "channels are 0..255");
        *channel[k] = static_cast<uint8_t>(value);
      }
    }
    classes.push_back(c);
  }
  try {
    return ClassPalette(classes);
  } catch (const std::invalid_argument& e) {
    badParam(name, e.what());
  }
}

SemanticOcTreeOptions mapOptionsFromRos(const ros::NodeHandle& nh) {
  SemanticOcTreeOptions map;
  nh.param("resolution", map.resolution, map.resolution);
  nh.param("num_stored_classes", map.num_stored_classes, map.num_stored_classes);
  SemanticSensorModel& s = map.sensor_model;
  nh.param("sensor_model/prob_hit", s.prob_hit, s.prob_hit);
  nh.param("sensor_model/prob_miss", s.prob_miss, s.prob_miss);
  nh.param("sensor_model/label_confidence", s.label_confidence, s.label_confidence);
  nh.param("sensor_model/clamp_min", s.clamp_min, s.clamp_min);
  nh.param("sensor_model/clamp_max", s.clamp_max, s.clamp_max);
  nh.param("sensor_model/prior_occupancy", s.prior_occupancy, s.prior_occupancy);
  map.palette = paletteFromParam(nh, "classes");
  try {
    map.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("map parameters: ") + e.what());
  }
  return map;
}

GridProjectionOptions projectionFromRos(const ros::NodeHandle& nh, const ClassPalette& palette) {
  GridProjectionOptions projection;
  std::vector<int> traversable;
  nh.param("traversable_classes", traversable, traversable);
  for (int id : traversable) {
    if (!palette.contains(static_cast<uint16_t>(id)) || id < 1 || id > 65535)
      badParam("traversable_classes", "class " + std::to_string(id) + " is not in ~classes");
    projection.traversable_classes.push_back(static_cast<uint16_t>(id));
  }
  nh.param("projection_min_z", projection.min_z, projection.min_z);
  nh.param("projection_max_z", projection.max_z, projection.max_z);
  if (!(projection.min_z < projection.max_z)) badParam("projection_min_z", "must be below ~projection_max_z");
  nh.param("projection_ground_z", projection.ground_z, projection.ground_z);
  if (!std::isfinite(projection.ground_z)) badParam("projection_ground_z", "must be finite");
  nh.param("projection_obstacle_occupancy", projection.obstacle_occupancy, projection.obstacle_occupancy);
  if (!(projection.obstacle_occupancy > 0.0 && projection.obstacle_occupancy < 1.0))
    badParam("projection_obstacle_occupancy", "must be a probability in (0, 1)");
  return projection;
}

MapperDescription mapperDescriptionFromRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh) {
  MapperDescription d;
  private_nh.param("map_topic", d.map_topic, std::string("semantic_octomap"));
  std::string mapping_node;
  private_nh.param("mapping_node", mapping_node, std::string("semantic_mapping"));
  const ros::NodeHandle mapper(nh, mapping_node);
  d.map_options = mapOptionsFromRos(mapper);
  d.projection = projectionFromRos(mapper, d.map_options.palette);
  return d;
}

MappingParams MappingParams::fromRos(const ros::NodeHandle& nh) {
  MappingParams p;
  nh.param("world_frame", p.world_frame, p.world_frame);
  nh.param("robot_id", p.robot_id, defaultRobotId());
  p.map = mapOptionsFromRos(nh);
  p.projection = projectionFromRos(nh, p.map.palette);
  std::string mode;
  nh.param("insertion_mode", mode, std::string("fast"));
  try {
    p.insertion.mode = insertionModeFromString(mode);
  } catch (const std::invalid_argument& e) {
    badParam("insertion_mode", e.what());
  }
  nh.param("max_range", p.insertion.max_range, p.insertion.max_range);
  p.keyframes.min_translation = nonNegativeParam(nh, "keyframe_min_translation", p.keyframes.min_translation);
  p.keyframes.min_rotation = nonNegativeParam(nh, "keyframe_min_rotation", p.keyframes.min_rotation);
  validateAsParams(p.keyframes, "keyframe_");

  std::string colour;
  nh.param("marker_colour", colour, std::string("class"));
  if (colour != "class" && colour != "height") badParam("marker_colour", "'class' or 'height', got '" + colour + "'");
  p.colour_by_height = colour == "height";
  nh.param("publish_rate", p.publish_rate, p.publish_rate);
  if (!(p.publish_rate > 0.0)) badParam("publish_rate", "must be positive");
  nh.param("tf_timeout", p.tf_timeout, p.tf_timeout);
  if (!(p.tf_timeout >= 0.0)) badParam("tf_timeout", "must not be negative");
  nh.param("compress_map", p.compress_map, p.compress_map);
  nh.param("queue_size", p.queue_size, p.queue_size);
  nh.param("map_file", p.map_file, p.map_file);
  nh.param("load_on_start", p.load_on_start, p.load_on_start);
  nh.param("save_on_shutdown", p.save_on_shutdown, p.save_on_shutdown);
  p.autosave_period = nonNegativeParam(nh, "autosave_period", p.autosave_period);
  p.trim_heap_period = nonNegativeParam(nh, "trim_heap_period", p.trim_heap_period);
  if (p.map_file.empty() && (p.load_on_start || p.save_on_shutdown || p.autosave_period > 0.0))
    badParam("map_file", "must name a file for ~load_on_start, ~save_on_shutdown or ~autosave_period");
  if (p.queue_size < 1) badParam("queue_size", "must be at least 1");
  if (p.world_frame.empty()) badParam("world_frame", "must not be empty");
  return p;
}

}  // namespace roam
