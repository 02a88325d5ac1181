#include "ssmi_planner/recent_obstacles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace roam {

void RecentObstaclesOptions::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(std::isfinite(min_z) && std::isfinite(max_z) && min_z < max_z, "min_z must be below max_z, both finite");
  require(std::isfinite(max_range) && max_range > 0.0, "max_range must be positive");
  require(std::isfinite(min_range) && min_range >= 0.0 && min_range < max_range,
          "min_range must be non-negative and below max_range");
  require(std::isfinite(lifetime) && lifetime > 0.0, "lifetime must be positive");
  require(min_scans >= 1, "min_scans must be at least 1");
  require(std::isfinite(vote_window) && vote_window > 0.0, "vote_window must be positive");
  require(std::isfinite(cell_size) && cell_size > 0.0, "cell_size must be positive");
}

RecentObstacles::RecentObstacles(const RecentObstaclesOptions& options) : options_(options) { options_.validate(); }

bool RecentObstacles::insert(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& sensor,
                             double ground_z, double stamp) {
  bool changed = expire(stamp);
  if (!sensor.allFinite() || !std::isfinite(ground_z) || !std::isfinite(stamp)) return changed;
  const double range2 = options_.max_range * options_.max_range;
  const double min_range2 = options_.min_range * options_.min_range;
  // Keys stay within int32 for any point closer than 1e8 cells to the origin.
  const double max_coordinate = 1e8 * options_.cell_size;
  scan_.clear();
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) continue;
    const double height = p.z() - ground_z;
    if (height > options_.max_z) continue;
    if ((p.head<2>() - sensor.head<2>()).squaredNorm() > range2) continue;
    if ((p - sensor).squaredNorm() < min_range2) continue;
    if (std::fabs(p.x()) > max_coordinate || std::fabs(p.y()) > max_coordinate) continue;
    const int32_t ix = static_cast<int32_t>(std::floor(p.x() / options_.cell_size));
    const int32_t iy = static_cast<int32_t>(std::floor(p.y() / options_.cell_size));
    Votes& v = scan_[key(ix, iy)];
    if (height <= options_.min_z) ++v.ground;
    else ++v.band;
  }
  for (const auto& [k, v] : scan_) {
    if (v.band <= v.ground) continue;
    auto [it, fresh] = cells_.try_emplace(k, Cell{stamp, 1});
    Cell& c = it->second;
    if (!fresh) {
      if (stamp == c.last_seen) continue;  // this scan again
      if (c.scans < options_.min_scans && stamp - c.last_seen > options_.vote_window) c.scans = 0;
      c.last_seen = std::max(c.last_seen, stamp);
      ++c.scans;
    }
    if (c.scans == options_.min_scans) {
      ++counted_;
      changed = true;
    }
  }
  return changed;
}

bool RecentObstacles::expire(double now) {
  bool changed = false;
  for (auto it = cells_.begin(); it != cells_.end();) {
    if (it->second.last_seen < now - options_.lifetime) {
      if (it->second.scans >= options_.min_scans) {
        --counted_;
        changed = true;
      }
      it = cells_.erase(it);
    } else {
      ++it;
    }
  }
  return changed;
}

std::vector<Eigen::Vector2d> RecentObstacles::obstacles() const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(counted_);
  for (const auto& [k, c] : cells_) {
    if (c.scans < options_.min_scans) continue;
    const int32_t ix = static_cast<int32_t>(static_cast<uint32_t>(k >> 32));
    const int32_t iy = static_cast<int32_t>(static_cast<uint32_t>(k));
    out.emplace_back((ix + 0.5) * options_.cell_size, (iy + 0.5) * options_.cell_size);
  }
  return out;
}

}  // namespace roam
