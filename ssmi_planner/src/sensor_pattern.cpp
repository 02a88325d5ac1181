#include "ssmi_planner/sensor_pattern.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace roam {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("SensorPattern: " + what);
}

}  // namespace

SensorPattern SensorPattern::pinhole(int width, int height, double fx, double fy, double cx, double cy, int columns,
                                     int rows, double max_range) {
  require(width > 0 && height > 0, "image size must be positive");
  require(fx > 0 && fy > 0 && std::isfinite(cx) && std::isfinite(cy), "focal lengths must be positive");
  require(columns >= 1 && rows >= 1 && columns <= width && rows <= height, "1..width columns and 1..height rows");
  require(max_range > 0 && std::isfinite(max_range), "max_range must be positive");
  SensorPattern pattern;
  pattern.max_range = max_range;
  // Pixel centres of an even grid: (i + 0.5) width / columns.
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const double u = (c + 0.5) * width / columns - 0.5, v = (r + 0.5) * height / rows - 0.5;
      pattern.directions.push_back(Eigen::Vector3d((u - cx) / fx, (v - cy) / fy, 1.0).normalized());
    }
  return pattern;
}

SensorPattern SensorPattern::lidar(int beams, double horizontal_fov, int rings, double min_elevation,
                                   double max_elevation, double max_range) {
  require(beams >= 1 && rings >= 1, "at least one beam and one ring");
  require(horizontal_fov > 0 && horizontal_fov <= 2 * M_PI, "horizontal_fov must lie in (0, 2 pi]");
  require(min_elevation <= max_elevation && std::fabs(min_elevation) < M_PI / 2 && std::fabs(max_elevation) < M_PI / 2,
          "elevations must be ordered and within (-pi/2, pi/2)");
  require(max_range > 0 && std::isfinite(max_range), "max_range must be positive");
  SensorPattern pattern;
  pattern.max_range = max_range;
  // A full circle has no duplicate last beam; a partial fan includes both edges.
  const bool full = horizontal_fov >= 2 * M_PI - 1e-9;
  for (int r = 0; r < rings; ++r) {
    const double elevation = rings == 1 ? 0.5 * (min_elevation + max_elevation)
                                        : min_elevation + (max_elevation - min_elevation) * r / (rings - 1);
    for (int b = 0; b < beams; ++b) {
      const double azimuth = full ? 2 * M_PI * b / beams
                                  : (beams == 1 ? 0.0 : -horizontal_fov / 2 + horizontal_fov * b / (beams - 1));
      pattern.directions.emplace_back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                      std::sin(elevation));
    }
  }
  return pattern;
}

std::vector<Eigen::Vector3d> SensorPattern::worldDirections(const Eigen::Isometry3d& world_T_sensor) const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(directions.size());
  for (const Eigen::Vector3d& d : directions) out.push_back(world_T_sensor.linear() * d);
  return out;
}

}  // namespace roam
