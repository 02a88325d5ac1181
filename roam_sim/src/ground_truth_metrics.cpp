#include "roam_sim/ground_truth_metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "semantic_octomap/map_statistics.h"

namespace roam {
namespace sim {

const ClassScores* MapMetrics::scoresOf(uint16_t class_id) const {
  for (const ClassScores& s : classes)
    if (s.class_id == class_id) return &s;
  return nullptr;
}

namespace {

// Tolerance on comparisons of voxel centres with the box and the ground band, so that
// a box border exactly on a centre includes it despite rounding.
constexpr double kEps = 1e-9;

}  // namespace

MapMetrics evaluateMap(const SemanticOcTree& map, const World& world, const MetricsOptions& options) {
  const Eigen::Vector3d& lo = options.min_corner;
  const Eigen::Vector3d& hi = options.max_corner;
  if (!lo.allFinite() || !hi.allFinite() || !std::isfinite(options.ground_max_z))
    throw std::invalid_argument("evaluateMap: the box and ground_max_z must be finite");
  if ((lo.array() > hi.array()).any()) throw std::invalid_argument("evaluateMap: min_corner > max_corner");
  if (options.ground_max_z < 0) throw std::invalid_argument("evaluateMap: ground_max_z < 0");
  if (options.class_tolerance != 0 && options.class_tolerance != 1)
    throw std::invalid_argument("evaluateMap: class_tolerance must be 0 or 1");
  const bool tolerant = options.class_tolerance == 1;

  const double res = map.getResolution();
  const double eps = kEps * std::max(1.0, res);

  // Key range of the voxels whose centres lie in the box, per axis.
  std::array<int, 3> kmin{}, count{};
  std::array<double, 3> first_centre{};
  for (int a = 0; a < 3; ++a) {
    octomap::key_type k0, k1;
    if (!map.coordToKeyChecked(lo[a], k0) || !map.coordToKeyChecked(hi[a], k1))
      throw std::invalid_argument("evaluateMap: the box leaves the map's key range on axis " + std::to_string(a));
    int i0 = k0, i1 = k1;
    if (map.keyToCoord(k0) < lo[a] - eps) ++i0;
    if (map.keyToCoord(k1) > hi[a] + eps) --i1;
    kmin[a] = i0;
    count[a] = std::max(0, i1 - i0 + 1);
    first_centre[a] = map.keyToCoord(k0) + (i0 - static_cast<int>(k0)) * res;
  }

  MapMetrics m;
  m.normalised_entropy = computeStatistics(map).normalised_entropy;
  const int nx = count[0], ny = count[1], nz = count[2];
  if (nx == 0 || ny == 0 || nz == 0) return m;

  const double band_top = lo.z() + options.ground_max_z + eps;

  // World classes of three z layers (k - 1, k, k + 1), each padded by one voxel in x, y.
  const int px = nx + 2, py = ny + 2;
  const auto cell = [px](int i, int j) { return static_cast<std::size_t>(j + 1) * px + (i + 1); };
  std::vector<uint16_t> below(static_cast<std::size_t>(px) * py), here(below.size()), above(below.size());
  const auto fillLayer = [&](int k, std::vector<uint16_t>& layer) {
    const double z = first_centre[2] + k * res;
    for (int j = -1; j <= ny; ++j) {
      const double y = first_centre[1] + j * res;
      for (int i = -1; i <= nx; ++i) layer[cell(i, j)] = world.classAt(Eigen::Vector3d(first_centre[0] + i * res, y, z));
    }
  };
  fillLayer(-1, below);
  fillLayer(0, here);

  std::vector<uint8_t> column_observable(static_cast<std::size_t>(nx) * ny, 0);
  std::vector<uint8_t> column_known(column_observable.size(), 0);
  struct Counts {
    std::size_t tp = 0, predicted = 0, actual = 0, recalled = 0;
  };
  // The most likely class the map holds occupied at a key; 0 for free or unknown.
  const auto predictedAt = [&map](const octomap::OcTreeKey& key) -> uint16_t {
    const SemanticOcTreeNode* node = map.search(key);
    return node && map.isNodeOccupied(node) ? node->semantics().mostLikelyClass() : 0;
  };
  std::map<uint16_t, Counts> counts;
  const int num_classes = map.model().num_classes;
  const double prior_entropy = cellEntropy(map.prior(), num_classes);
  double entropy_sum = 0.0;

  for (int k = 0; k < nz; ++k) {
    fillLayer(k + 1, above);
    const bool in_band = first_centre[2] + k * res <= band_top;
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = cell(i, j);
        const uint16_t world_class = here[c];
        const bool surface = world_class != 0 && (here[c - 1] == 0 || here[c + 1] == 0 || here[c - px] == 0 ||
                                                  here[c + px] == 0 || below[c] == 0 || above[c] == 0);
        const bool observable = world_class == 0 || surface;
        const octomap::OcTreeKey key(static_cast<octomap::key_type>(kmin[0] + i),
                                     static_cast<octomap::key_type>(kmin[1] + j),
                                     static_cast<octomap::key_type>(kmin[2] + k));
        // The map is searched only where its answer is used.
        if (!observable && !in_band) continue;
        const SemanticOcTreeNode* node = map.search(key);
        const std::size_t column = static_cast<std::size_t>(j) * nx + i;
        if (in_band) {
          if (observable) column_observable[column] = 1;
          if (node) column_known[column] = 1;
        }
        if (!observable) continue;
        ++m.observable_voxels;
        entropy_sum += node ? cellEntropy(node->semantics(), num_classes) : prior_entropy;
        const uint16_t predicted = node && map.isNodeOccupied(node) ? node->semantics().mostLikelyClass() : 0;
        if (surface) {
          ++m.surface_voxels;
          Counts& n = counts[world_class];
          ++n.actual;
          bool found = predicted == world_class;
          for (int a = 0; tolerant && !found && a < 3; ++a)
            for (int step : {-1, 1}) {
              octomap::OcTreeKey neighbour = key;
              neighbour[a] = static_cast<octomap::key_type>(neighbour[a] + step);
              if (predictedAt(neighbour) == world_class) found = true;
            }
          n.recalled += found;
        }
        if (!node) continue;
        ++m.known_voxels;
        if (predicted == 0) continue;
        Counts& n = counts[predicted];
        ++n.predicted;
        const bool right = (surface && predicted == world_class) ||
                           (tolerant && (here[c] == predicted || here[c - 1] == predicted || here[c + 1] == predicted ||
                                         here[c - px] == predicted || here[c + px] == predicted ||
                                         below[c] == predicted || above[c] == predicted));
        n.tp += right;
      }
    }
    std::swap(below, here);
    std::swap(here, above);
  }

  for (std::size_t c = 0; c < column_observable.size(); ++c) {
    if (!column_observable[c]) continue;
    ++m.ground_columns;
    if (column_known[c]) ++m.covered_columns;
  }
  if (m.observable_voxels && prior_entropy > 0.0) m.box_entropy = entropy_sum / (m.observable_voxels * prior_entropy);
  m.volume_coverage = m.observable_voxels ? static_cast<double>(m.known_voxels) / m.observable_voxels : 0.0;
  m.ground_coverage = m.ground_columns ? static_cast<double>(m.covered_columns) / m.ground_columns : 0.0;
  for (const auto& [id, n] : counts) {
    ClassScores s;
    s.class_id = id;
    s.true_positives = n.tp;
    s.predicted = n.predicted;
    s.actual = n.actual;
    s.recalled = n.recalled;
    m.classes.push_back(s);
  }
  return m;
}

}  // namespace sim
}  // namespace roam
