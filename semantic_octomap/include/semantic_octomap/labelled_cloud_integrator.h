#ifndef SEMANTIC_OCTOMAP_LABELLED_CLOUD_INTEGRATOR_H
#define SEMANTIC_OCTOMAP_LABELLED_CLOUD_INTEGRATOR_H

// OcTreeKey.h is not self-contained: it needs <cstdint>, <cstddef> and <vector> first.
#include <cstddef>
#include <cstdint>
#include <vector>
#include <octomap/OcTreeKey.h>

#include <array>
#include <string>

#include "semantic_octomap/labelled_cloud.h"
#include "semantic_octomap/morton_hash_index.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// How the rays of a cloud are cast (cf. octomap insertPointCloud's `discretize`).
enum class InsertionMode {
  kExact,  ///< one ray per point, to the point (discretize = false)
  kFast,   ///< end points grouped per voxel, one ray per occupied voxel, to its centre (discretize = true)
};

/// Parses "exact" / "fast"; throws std::invalid_argument otherwise.
InsertionMode insertionModeFromString(const std::string& name);

struct InsertionOptions {
  InsertionMode mode = InsertionMode::kFast;
  /// Points farther than this [m] only clear space up to max_range; <= 0: no limit.
  double max_range = -1.0;
};

/// What happened to the points of one cloud.
struct InsertionReport {
  size_t points = 0;              ///< points in the cloud
  size_t inserted = 0;            ///< labelled end points used (hit, or clipped to a free ray)
  size_t free_rays = 0;           ///< points labelled 0 (free space): free ray, no end point
  size_t clipped = 0;             ///< beyond max_range: free ray only
  size_t skipped_nonfinite = 0;   ///< NaN / inf coordinates
  size_t skipped_out_of_bounds = 0;  ///< outside the octree's key range
  size_t skipped_unknown_class = 0;  ///< class id neither 0 nor in the palette
  size_t free_voxels = 0;         ///< voxels updated as free
  size_t occupied_voxels = 0;     ///< voxels updated as occupied
  bool sensor_origin_valid = true;   ///< false: the whole cloud was dropped

  size_t skipped() const { return skipped_nonfinite + skipped_out_of_bounds + skipped_unknown_class; }
};

/// Inserts labelled clouds into a SemanticOcTree (Sec. 3.4): rays are cast with
/// OctoMap's computeRayKeys, free keys are deduplicated, occupied wins over free and
/// every voxel is updated exactly once per cloud. A voxel hit by several points takes
/// their majority label (ties: the smallest class id) and their mean colour. A point
/// labelled 0 (kFreeClassId) is a free ray only: the sensor saw free space up to it.
/// Keeps its scratch buffers between clouds; not thread-safe.
class LabelledCloudIntegrator {
 public:
  explicit LabelledCloudIntegrator(InsertionOptions options = {}) : options_(options) {}
  const InsertionOptions& options() const { return options_; }

  /// Throws std::invalid_argument if labels / colours do not match the points in size.
  InsertionReport integrate(SemanticOcTree& tree, const LabelledCloud& cloud, const octomap::point3d& sensor_origin);

 private:
  /// Label votes and colour sum of one occupied voxel.
  struct VoxelVotes {
    static constexpr int kInline = 4;
    uint16_t labels[kInline];
    uint32_t counts[kInline];
    uint8_t num_labels = 0;
    int32_t overflow = -1;  ///< index into overflow_votes_ when > kInline distinct labels
    uint32_t colour_sum[3] = {0, 0, 0};
    uint32_t colour_count = 0;
  };
  void vote(uint32_t voxel, uint16_t label, const Rgb* colour);
  uint16_t majorityLabel(const VoxelVotes& votes) const;
  void castFreeRay(SemanticOcTree& tree, const octomap::point3d& origin, const octomap::point3d& end);

  InsertionOptions options_;
  MortonHashIndex occupied_;
  MortonHashIndex free_;
  static constexpr int kRecentFreeBits = 11;
  std::array<uint64_t, 1u << kRecentFreeBits> recent_free_;
  std::vector<VoxelVotes> votes_;
  std::vector<std::vector<std::pair<uint16_t, uint32_t>>> overflow_votes_;
  std::vector<octomap::point3d> exact_ends_;   ///< exact mode: the valid points
  std::vector<uint32_t> exact_voxels_;         ///< exact mode: their voxel index
  octomap::KeyRay ray_;
  std::vector<VoxelObservation> observations_;
};

}  // namespace roam

#endif
