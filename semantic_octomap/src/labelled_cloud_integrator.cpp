#include "semantic_octomap/labelled_cloud_integrator.h"

#include <cmath>
#include <stdexcept>

#include "semantic_octomap/morton.h"

namespace roam {
namespace {

bool isFinite(const octomap::point3d& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

}  // namespace

InsertionMode insertionModeFromString(const std::string& name) {
  if (name == "exact") return InsertionMode::kExact;
  if (name == "fast") return InsertionMode::kFast;
  throw std::invalid_argument("insertion mode must be 'exact' or 'fast', got '" + name + "'");
}

void LabelledCloudIntegrator::vote(uint32_t voxel, uint16_t label, const Rgb* colour) {
  if (voxel == votes_.size()) votes_.emplace_back();
  VoxelVotes& v = votes_[voxel];
  if (colour) {
    v.colour_sum[0] += colour->r;
    v.colour_sum[1] += colour->g;
    v.colour_sum[2] += colour->b;
    ++v.colour_count;
  }
  for (int i = 0; i < v.num_labels; ++i)
    if (v.labels[i] == label) {
      ++v.counts[i];
      return;
    }
  if (v.num_labels < VoxelVotes::kInline) {
    v.labels[v.num_labels] = label;
    v.counts[v.num_labels++] = 1;
    return;
  }
  if (v.overflow < 0) {
    v.overflow = static_cast<int32_t>(overflow_votes_.size());
    overflow_votes_.emplace_back();
  }
  for (auto& lc : overflow_votes_[v.overflow])
    if (lc.first == label) {
      ++lc.second;
      return;
    }
  overflow_votes_[v.overflow].emplace_back(label, 1);
}

uint16_t LabelledCloudIntegrator::majorityLabel(const VoxelVotes& v) const {
  uint16_t best = v.labels[0];
  uint32_t best_count = 0;
  auto consider = [&](uint16_t label, uint32_t count) {
    if (count > best_count || (count == best_count && label < best)) {
      best = label;
      best_count = count;
    }
  };
  for (int i = 0; i < v.num_labels; ++i) consider(v.labels[i], v.counts[i]);
  if (v.overflow >= 0)
    for (const auto& lc : overflow_votes_[v.overflow]) consider(lc.first, lc.second);
  return best;
}

void LabelledCloudIntegrator::castFreeRay(SemanticOcTree& tree, const octomap::point3d& origin,
                                          const octomap::point3d& end) {
  if (!tree.computeRayKeys(origin, end, ray_)) return;
  bool inserted;
  for (const octomap::OcTreeKey& key : ray_) {
    // Rays from one origin share most voxels near it; a small direct-mapped filter
    // that fits the L1 cache drops those repeats before the large hash table.
    const uint64_t code = mortonCode(key);
    uint64_t& recent = recent_free_[(code * 0x9E3779B97F4A7C15ULL) >> (64 - kRecentFreeBits)];
    if (recent == code) continue;
    recent = code;
    free_.insert(code, inserted);
  }
}

InsertionReport LabelledCloudIntegrator::integrate(SemanticOcTree& tree, const LabelledCloud& cloud,
                                                   const octomap::point3d& origin) {
  if (cloud.labels.size() != cloud.points.size())
    throw std::invalid_argument("LabelledCloudIntegrator: " + std::to_string(cloud.labels.size()) + " labels for " +
                                std::to_string(cloud.points.size()) + " points");
  if (!cloud.colours.empty() && cloud.colours.size() != cloud.points.size())
    throw std::invalid_argument("LabelledCloudIntegrator: " + std::to_string(cloud.colours.size()) +
                                " colours for " + std::to_string(cloud.points.size()) + " points");
  InsertionReport report;
  report.points = cloud.size();
  octomap::OcTreeKey origin_key;
  if (!isFinite(origin) || !tree.coordToKeyChecked(origin, origin_key)) {
    report.sensor_origin_valid = false;
    return report;
  }

  occupied_.clear();
  free_.clear();
  recent_free_.fill(~uint64_t(0));
  votes_.clear();
  overflow_votes_.clear();
  observations_.clear();
  const bool exact = options_.mode == InsertionMode::kExact;
  const bool limited = options_.max_range > 0.0;
  const double max_range = options_.max_range;
  const ClassPalette& palette = tree.palette();
  const bool has_colour = !cloud.colours.empty();

  uint64_t last_code = ~uint64_t(0);  // no voxel has this code (48-bit keys)
  uint32_t last_voxel = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const octomap::point3d& p = cloud.points[i];
    if (!isFinite(p)) {
      ++report.skipped_nonfinite;
      continue;
    }
    const uint16_t label = cloud.labels[i];
    if (label == kFreeClassId) {
      // Class 0 is free space (Sec. 3.2): a ray that saw nothing up to p, e.g. a
      // pixel without depth return; it clears space but marks no end point.
      if (!(limited && (p - origin).norm() > max_range)) {
        ++report.free_rays;
        castFreeRay(tree, origin, p);
      } else {
        ++report.clipped;
        castFreeRay(tree, origin, origin + (p - origin).normalized() * static_cast<float>(max_range));
      }
      continue;
    }
    if (!palette.contains(label)) {
      ++report.skipped_unknown_class;
      continue;
    }
    octomap::OcTreeKey key;
    if (!tree.coordToKeyChecked(p, key)) {
      ++report.skipped_out_of_bounds;
      continue;
    }
    ++report.inserted;
    if (exact && limited && (p - origin).norm() > max_range) {
      ++report.clipped;
      castFreeRay(tree, origin, origin + (p - origin).normalized() * static_cast<float>(max_range));
      continue;
    }
    // Neighbouring pixels mostly fall into the same voxel: skip the hash lookup then.
    const uint64_t code = mortonCode(key);
    if (code != last_code) {
      bool inserted;
      last_voxel = occupied_.insert(code, inserted);
      last_code = code;
    }
    vote(last_voxel, label, has_colour ? &cloud.colours[i] : nullptr);
    if (exact) castFreeRay(tree, origin, p);
  }

  // Fast mode: one ray per occupied voxel, to its centre; the range limit applies to
  // the centre, as in octomap's computeDiscreteUpdate.
  std::vector<bool> clipped(occupied_.size(), false);
  if (!exact) {
    for (uint32_t v = 0; v < occupied_.size(); ++v) {
      const octomap::point3d centre = tree.keyToCoord(keyFromMorton(occupied_.codes()[v]));
      if (limited && (centre - origin).norm() > max_range) {
        clipped[v] = true;
        for (int i = 0; i < votes_[v].num_labels; ++i) report.clipped += votes_[v].counts[i];
        castFreeRay(tree, origin, origin + (centre - origin).normalized() * static_cast<float>(max_range));
      } else {
        castFreeRay(tree, origin, centre);
      }
    }
  }

  // Occupied wins over free; every voxel gets one observation.
  observations_.reserve(free_.size() + occupied_.size());
  for (uint64_t code : free_.codes()) {
    const uint32_t v = occupied_.find(code);
    if (v == MortonHashIndex::kAbsent || clipped[v]) observations_.push_back({code, kFreeClassId, false, {}});
  }
  report.free_voxels = observations_.size();
  for (uint32_t v = 0; v < occupied_.size(); ++v) {
    if (clipped[v]) continue;
    const VoxelVotes& votes = votes_[v];
    VoxelObservation obs{occupied_.codes()[v], majorityLabel(votes), votes.colour_count > 0, {}};
    if (obs.has_colour)
      obs.colour = {static_cast<uint8_t>(votes.colour_sum[0] / votes.colour_count),
                    static_cast<uint8_t>(votes.colour_sum[1] / votes.colour_count),
                    static_cast<uint8_t>(votes.colour_sum[2] / votes.colour_count)};
    observations_.push_back(obs);
  }
  report.occupied_voxels = observations_.size() - report.free_voxels;
  tree.integrateObservations(observations_);
  return report;
}

}  // namespace roam
