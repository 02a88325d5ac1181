// bench_mapping: times SemanticOcTree insertion (through LabelledCloudIntegrator)
// against octomap::OcTree on the same inputs, in one process and one thread, and
// checks leaf for leaf that with a one-class palette both build the same map.
//
//   bench_mapping [scan file | shared directory]
//
// Inputs:
//  (a) OctoMap's real scan (data/octomap_scan.dat.bz2 in ../shared, sensor at the
//      origin), every point labelled class 1, inserted at 0.1 m and 0.2 m:
//      semantic `exact` against insertPointCloud(discretize = false) and semantic
//      `fast` against insertPointCloud(discretize = true), no max range;
//  (b) a synthetic labelled 640x480 depth stream of a street (tools/synthetic_scene;
//      10 frames, 6 classes, range noise, 5% wrong labels) fused at 0.2 m with a
//      10 m max range. Its maps are timed and sized, not compared: with six classes a
//      leaf's occupancy is the log-sum of per-class log-odds, each clamped alone, so
//      it rightly differs from OcTree's single clamped value.
// Prints one `name: value` line per figure, then the targets and whether each is
// met. Exits 1 if the one-class maps differ (or the scan is missing), 0 otherwise:
// a missed speed target is a result, not a failure.

#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "semantic_octomap/labelled_cloud_integrator.h"
#include "semantic_octomap/semantic_octree.h"
#include "semantic_octomap/xyz_scan_file.h"
#include "tools/synthetic_scene.h"

namespace {

namespace fs = std::filesystem;
using octomap::point3d;
using roam::InsertionMode;
namespace synthetic = roam::synthetic;
namespace street = roam::synthetic::street;

// Odd, so that the median is a measured value; it discards an outlier such as a
// first run slowed by page faults.
constexpr int kRepetitions = 3;
constexpr double kLogOddsTolerance = 1e-4;
constexpr const char* kScanInShared = "data/octomap_scan.dat.bz2";
const point3d kScanOrigin(0.0f, 0.0f, 0.0f);

// --- Finding the scan -------------------------------------------------------------

fs::path scanIn(const fs::path& place) { return fs::is_directory(place) ? place / kScanInShared : place; }

// The checkout this file was compiled from (CMake passes absolute source paths) and
// every directory above the executable (a build tree inside the checkout): each may
// be the repository that ../shared sits beside.
std::vector<fs::path> repositoryGuesses() {
  std::vector<fs::path> guesses;
  const fs::path source(__FILE__);
  if (source.is_absolute()) guesses.push_back(source.parent_path().parent_path().parent_path());
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error)
    for (fs::path dir = executable.parent_path(); dir.has_relative_path(); dir = dir.parent_path())
      guesses.push_back(dir);
  return guesses;
}

// An explicit place (argv[1], else ROAM_SHARED_DIR) is the only candidate, so a typo
// is reported rather than silently replaced by another copy of the data.
std::vector<fs::path> scanCandidates(int argc, char** argv) {
  if (argc > 1) return {scanIn(argv[1])};
  if (const char* shared = std::getenv("ROAM_SHARED_DIR")) return {fs::path(shared) / kScanInShared};
  std::vector<fs::path> candidates{fs::path("../shared") / kScanInShared};
  for (const fs::path& repository : repositoryGuesses())
    candidates.push_back((repository / ".." / "shared" / kScanInShared).lexically_normal());
  return candidates;
}

/// The scan's path, or an empty path after printing where it was looked for.
fs::path findScan(int argc, char** argv) {
  const std::vector<fs::path> candidates = scanCandidates(argc, argv);
  for (const fs::path& candidate : candidates)
    if (fs::is_regular_file(candidate)) return candidate;
  std::fprintf(stderr, "bench_mapping: error: the scan %s was not found; looked at:\n", kScanInShared);
  for (const fs::path& candidate : candidates) std::fprintf(stderr, "  %s\n", candidate.c_str());
  std::fprintf(stderr, "pass the scan or the shared directory as argument, or set ROAM_SHARED_DIR\n");
  return {};
}

// --- Measuring --------------------------------------------------------------------

template <class Work>
double millisecondsOf(Work&& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// Swapping the order every round spreads cache warm-up and CPU frequency changes
// evenly over both implementations.
template <class A, class B>
void runInAlternatingOrder(int round, A&& a, B&& b) {
  if (round % 2 == 0) {
    a();
    b();
  } else {
    b();
    a();
  }
}

// Leaves of `from` that `in` does not reproduce: no node at the key, or log-odds more
// than kLogOddsTolerance apart. search() descends as deep as `in` goes, so a region
// pruned in one tree and split in the other is compared voxel against covering leaf.
template <class From, class In>
size_t leavesNotMatchedIn(const From& from, const In& in) {
  size_t mismatched = 0;
  for (auto it = from.begin_leafs(), end = from.end_leafs(); it != end; ++it) {
    const auto* node = in.search(it.getKey());
    if (!node || std::abs(node->getLogOdds() - it->getLogOdds()) > kLogOddsTolerance) ++mismatched;
  }
  return mismatched;
}

// --- (a) The real scan ------------------------------------------------------------

struct Scan {
  octomap::Pointcloud points;
  roam::LabelledCloud labelled;  ///< the same points, all class 1
};

Scan loadScan(const fs::path& path) {
  Scan scan;
  for (const point3d& p : roam::readXyzScanFile(path.string())) {
    scan.points.push_back(p);
    scan.labelled.push_back(p, 1);
  }
  return scan;
}

struct ScanResult {
  double semantic_ms = 0.0;
  double octree_ms = 0.0;
  size_t semantic_leaves = 0;
  size_t octree_leaves = 0;
  size_t mismatched_leaves = 0;
};

// One measurement = one cloud into a fresh tree, with a fresh integrator: OcTree
// allocates its key sets anew on every call too.
ScanResult benchmarkScan(const Scan& scan, double resolution, InsertionMode mode) {
  roam::SemanticOcTreeOptions options;  // the default palette has one class
  options.resolution = resolution;
  const bool discretize = mode == InsertionMode::kFast;
  std::unique_ptr<roam::SemanticOcTree> semantic;
  std::unique_ptr<octomap::OcTree> octree;
  std::vector<double> semantic_ms, octree_ms;
  for (int round = 0; round < kRepetitions; ++round) {
    semantic = std::make_unique<roam::SemanticOcTree>(options);
    octree = std::make_unique<octomap::OcTree>(resolution);
    runInAlternatingOrder(
        round,
        [&] {
          roam::LabelledCloudIntegrator integrator({mode, -1.0});
          semantic_ms.push_back(millisecondsOf([&] { integrator.integrate(*semantic, scan.labelled, kScanOrigin); }));
        },
        [&] {
          octree_ms.push_back(millisecondsOf(
              [&] { octree->insertPointCloud(scan.points, kScanOrigin, -1.0, /*lazy_eval=*/false, discretize); }));
        });
  }
  ScanResult result;
  result.semantic_ms = median(semantic_ms);
  result.octree_ms = median(octree_ms);
  result.semantic_leaves = semantic->getNumLeafNodes();
  result.octree_leaves = octree->getNumLeafNodes();
  result.mismatched_leaves = leavesNotMatchedIn(*octree, *semantic) + leavesNotMatchedIn(*semantic, *octree);
  return result;
}

// --- (b) The synthetic labelled depth stream ----------------------------------------

struct Frame {
  point3d origin;
  octomap::Pointcloud points;    ///< world frame, for OcTree
  roam::LabelledCloud labelled;  ///< the same points with their labels
};

constexpr double kStreamMaxRange = 10.0;
// Pixels that see nothing within the max range still clear space up to it: they get
// an end point beyond it, which both implementations clip to a 10 m free ray.
constexpr double kBeyondMaxRange = 12.0;
// Any palette class will do for those (the integrator drops unknown classes before
// it clips); the label of a clipped ray is never used.
constexpr uint16_t kClippedRayLabel = street::kRoad;

// The street scene (synthetic_scene) seen by a 640x480 camera with range noise
// (0.1 m, along the ray) and 5% labels replaced uniformly by another class.
Frame renderFrame(const synthetic::Scene& scene, const synthetic::CameraPose& pose, std::mt19937& rng) {
  const synthetic::Intrinsics camera = street::camera();
  synthetic::RenderOptions options;
  options.max_range = kStreamMaxRange;
  options.noise.range_sigma = 0.1;
  options.noise.mislabel_rate = 0.05;
  options.noise.classes = street::classIds();
  const synthetic::Rendering image = synthetic::render(scene, camera, pose, options, rng);
  Frame frame;
  frame.origin = pose.position;
  const size_t pixels = static_cast<size_t>(camera.width) * camera.height;
  frame.points.reserve(pixels);
  frame.labelled.points.reserve(pixels);
  frame.labelled.labels.reserve(pixels);
  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u) {
      const size_t i = image.index(u, v);
      const bool returned = image.range[i] > 0.0f;
      const float range = returned ? image.range[i] : static_cast<float>(kBeyondMaxRange);
      const uint16_t label = returned ? image.labels[i] : kClippedRayLabel;
      const point3d end = pose.position + pose.pixelRay(camera, u, v) * range;
      frame.points.push_back(end);
      frame.labelled.push_back(end, label);
    }
  return frame;
}

// The camera drives down the middle of the street at 0.5 m per frame, panning gently.
std::vector<Frame> renderStream(int frames) {
  const synthetic::Scene scene = street::makeScene();
  std::mt19937 rng(20240611);  // fixed: the same stream on every run
  std::vector<Frame> stream;
  stream.reserve(frames);  // Pointcloud cannot move: growing would copy every frame
  for (int i = 0; i < frames; ++i) {
    const auto pose = synthetic::CameraPose::fromYawPitch(point3d(0.5f * i, 0.0f, 1.5f), 0.25 * std::sin(0.8 * i));
    stream.push_back(renderFrame(scene, pose, rng));
  }
  return stream;
}

struct StreamResult {
  double semantic_ms_per_frame = 0.0;
  double octree_ms_per_frame = 0.0;
  size_t semantic_leaves = 0;
  size_t octree_leaves = 0;
  size_t semantic_bytes = 0;
  size_t octree_bytes = 0;
};

// Each round fuses the whole stream into one fresh tree per implementation (the map
// grows frame by frame, as on a robot), with one integrator kept across frames.
StreamResult benchmarkStream(const std::vector<Frame>& stream, double resolution, InsertionMode mode) {
  roam::SemanticOcTreeOptions options;
  options.resolution = resolution;
  options.palette = street::palette();
  const bool discretize = mode == InsertionMode::kFast;
  std::unique_ptr<roam::SemanticOcTree> semantic;
  std::unique_ptr<octomap::OcTree> octree;
  std::vector<double> semantic_ms, octree_ms;
  for (int round = 0; round < kRepetitions; ++round) {
    semantic = std::make_unique<roam::SemanticOcTree>(options);
    octree = std::make_unique<octomap::OcTree>(resolution);
    roam::LabelledCloudIntegrator integrator({mode, kStreamMaxRange});
    double semantic_total = 0.0, octree_total = 0.0;
    for (size_t f = 0; f < stream.size(); ++f) {
      const Frame& frame = stream[f];
      runInAlternatingOrder(
          round + static_cast<int>(f),
          [&] { semantic_total += millisecondsOf([&] { integrator.integrate(*semantic, frame.labelled, frame.origin); }); },
          [&] {
            octree_total += millisecondsOf([&] {
              octree->insertPointCloud(frame.points, frame.origin, kStreamMaxRange, /*lazy_eval=*/false, discretize);
            });
          });
    }
    semantic_ms.push_back(semantic_total / stream.size());
    octree_ms.push_back(octree_total / stream.size());
  }
  StreamResult result;
  result.semantic_ms_per_frame = median(semantic_ms);
  result.octree_ms_per_frame = median(octree_ms);
  result.semantic_leaves = semantic->getNumLeafNodes();
  result.octree_leaves = octree->getNumLeafNodes();
  result.semantic_bytes = semantic->memoryUsage();
  result.octree_bytes = octree->memoryUsage();
  return result;
}

// --- Reporting --------------------------------------------------------------------

void printFigure(const std::string& name, double value) { std::printf("%s: %.3f\n", name.c_str(), value); }
void printCount(const std::string& name, size_t value) { std::printf("%s: %zu\n", name.c_str(), value); }

std::string withResolution(const std::string& name, double resolution) {
  std::ostringstream s;
  s << name << '_' << resolution;
  return s.str();
}

/// Prints a scan comparison; returns the semantic / OcTree time ratio.
double reportScan(const std::string& mode, const std::string& octree_name, double resolution, const ScanResult& r) {
  const double ratio = r.semantic_ms / r.octree_ms;
  printFigure(withResolution("scan_ms_" + mode, resolution), r.semantic_ms);
  printFigure(withResolution("scan_ms_" + octree_name, resolution), r.octree_ms);
  printFigure(withResolution(mode + "_ratio", resolution), ratio);
  printCount(withResolution("scan_leaves_" + mode, resolution), r.semantic_leaves);
  printCount(withResolution("scan_leaves_" + octree_name, resolution), r.octree_leaves);
  printCount(withResolution("mismatched_leaves_" + mode, resolution), r.mismatched_leaves);
  return ratio;
}

void reportStream(const std::string& mode, const std::string& octree_name, double resolution, const StreamResult& r) {
  printFigure(withResolution("frame_ms_" + mode, resolution), r.semantic_ms_per_frame);
  printFigure(withResolution("frame_ms_" + octree_name, resolution), r.octree_ms_per_frame);
  printFigure(withResolution("frame_ratio_" + mode, resolution), r.semantic_ms_per_frame / r.octree_ms_per_frame);
  printCount(withResolution("stream_leaves_" + mode, resolution), r.semantic_leaves);
  printCount(withResolution("stream_leaves_" + octree_name, resolution), r.octree_leaves);
}

// Other work on the machine slows both implementations but not equally; the load
// tells a reader of the absolute times (frame_ms_*) how much to trust them.
void printLoadAverage() {
  double load = 0.0;
  if (getloadavg(&load, 1) == 1) printFigure("load_average_1min", load);
}

void printTarget(const std::string& condition, bool met) {
  std::printf("target %s: %s\n", condition.c_str(), met ? "met" : "missed");
}

void printUsage(std::FILE* out) {
  std::fprintf(out,
               "usage: bench_mapping [scan file | shared directory]\n"
               "  default: $ROAM_SHARED_DIR, else ../shared, else ../shared beside the repository\n");
}

int run(int argc, char** argv) {
  const fs::path scan_path = findScan(argc, argv);
  if (scan_path.empty()) return 1;
  const Scan scan = loadScan(scan_path);
  std::printf("scan_file: %s\n", scan_path.c_str());
  printCount("scan_points", scan.points.size());
  printCount("repetitions", kRepetitions);
  printLoadAverage();

  double exact_ratio = 0.0, fast_ratio = 0.0;
  size_t mismatched_leaves = 0;
  for (double resolution : {0.1, 0.2}) {
    const ScanResult exact = benchmarkScan(scan, resolution, InsertionMode::kExact);
    exact_ratio = std::max(exact_ratio, reportScan("exact", "octree", resolution, exact));
    const ScanResult fast = benchmarkScan(scan, resolution, InsertionMode::kFast);
    fast_ratio = std::max(fast_ratio, reportScan("fast", "octree_discrete", resolution, fast));
    mismatched_leaves += exact.mismatched_leaves + fast.mismatched_leaves;
  }
  printFigure("exact_ratio", exact_ratio);
  printFigure("fast_ratio", fast_ratio);

  constexpr int kFrames = 10;
  constexpr double kStreamResolution = 0.2;
  const std::vector<Frame> stream = renderStream(kFrames);
  printCount("stream_frames", stream.size());
  printCount("stream_points_per_frame", stream.front().points.size());
  const StreamResult exact = benchmarkStream(stream, kStreamResolution, InsertionMode::kExact);
  reportStream("exact", "octree", kStreamResolution, exact);
  const StreamResult fast = benchmarkStream(stream, kStreamResolution, InsertionMode::kFast);
  reportStream("fast", "octree_discrete", kStreamResolution, fast);

  const double bytes_per_leaf = static_cast<double>(fast.semantic_bytes) / fast.semantic_leaves;
  const double bytes_per_leaf_octree = static_cast<double>(fast.octree_bytes) / fast.octree_leaves;
  printFigure("bytes_per_leaf", bytes_per_leaf);
  printFigure("bytes_per_leaf_octree", bytes_per_leaf_octree);
  printFigure("bytes_per_leaf_ratio", bytes_per_leaf / bytes_per_leaf_octree);
  printCount("mismatched_leaves", mismatched_leaves);

  printTarget("exact_ratio <= 1.2", exact_ratio <= 1.2);
  printTarget("fast_ratio <= 2.0", fast_ratio <= 2.0);
  printTarget("frame_ms_fast_0.2 <= 20", fast.semantic_ms_per_frame <= 20.0);
  printTarget("bytes_per_leaf_ratio <= 2.0", bytes_per_leaf / bytes_per_leaf_octree <= 2.0);
  printTarget("mismatched_leaves == 0", mismatched_leaves == 0);
  return mismatched_leaves == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    printUsage(stdout);
    return 0;
  }
  if (argc > 2) {
    printUsage(stderr);
    return 1;
  }
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mapping: error: %s\n", e.what());
    return 1;
  }
}
