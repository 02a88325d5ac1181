// bench_information: what semantic run-length encoding (Def. 3, Prop. 3) saves.
// Builds a semantic map from a simulated drive down the street of
// semantic_octomap/tools/synthetic_scene.h (20 labelled 640x480 frames, range and label
// noise) at 0.2 m and 0.1 m, then evaluates 3-D candidate poses with 3072 rays of 10 m
// (a 64x48 pinhole pattern) and prints, per resolution:
//   q_over_n      mean runs per ray / elements per ray (rays stop where they are blocked,
//                 TrajectoryInformation::kLogFreeLimit)
//   srle_speedup  SSMI time over the elements (every element its own run) / over the runs
//   pose_ms       ray casting + SSMI by runs, per candidate pose
//   pose_wall_ms  the same by the wall clock
// and whether the targets (q_over_n <= 0.2 at 0.2 m, srle_speedup >= 5, pose_ms <= 5) are met.
// Times are the measuring thread's CPU time: on a shared machine, phases of a few
// milliseconds timed by the wall clock absorb whole time slices of other processes;
// on an idle one both clocks agree.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

#include "ssmi_planner/semantic_information.h"
#include "ssmi_planner/sensor_pattern.h"
#include "ssmi_planner/trajectory_information.h"
#include "street_drive.h"

namespace {

using namespace roam;
using namespace roam::synthetic;

constexpr int kFrames = 20;
constexpr double kMaxRange = StreetDrive::kMaxRange;

/// [s] CPU time of the calling thread (POSIX).
double now() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
double wallNow() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

SrleRay elementByElement(const SrleRay& ray) {
  SrleRay expanded;
  expanded.elements = ray.elements;
  for (const SrleRun& r : ray.runs)
    for (int j = 0; j < r.width; ++j) expanded.runs.push_back({1, r.log_odds});
  return expanded;
}

struct Figures {
  double q_over_n, srle_speedup, pose_ms, pose_wall_ms, nats_per_pose;
};

Figures measure(const SemanticOcTree& tree) {
  const Intrinsics camera = street::camera();
  const SensorPattern pattern =
      SensorPattern::pinhole(camera.width, camera.height, camera.fx, camera.fy, camera.cx, camera.cy, 64, 48, kMaxRange);
  double runs = 0, elements = 0, cast_s = 0, by_runs_s = 0, by_elements_s = 0, pose_wall_s = 0, nats = 0, check = 0;
  const int poses = 12;
  SrleRayCaster caster(tree);
  caster.setLogFreeLimit(TrajectoryInformation::kLogFreeLimit);
  for (int p = 0; p < poses; ++p) {
    // Candidate poses along the mapped part of the street, looking ahead or aside.
    const CameraPose pose = CameraPose::fromYawPitch(point3d(0.8f * p, 0.3f, 1.5f), 0.6 * std::cos(1.3 * p), 0.1);
    std::vector<SrleRay> rays;
    const double wall0 = wallNow(), t0 = now();
    for (int v = 0; v < 48; ++v)
      for (int u = 0; u < 64; ++u) {
        const Eigen::Vector3d& d = pattern.directions[v * 64 + u];
        const point3d world = pose.right * static_cast<float>(d.x()) + pose.down * static_cast<float>(d.y()) +
                              pose.forward * static_cast<float>(d.z());
        rays.push_back(caster.cast(pose.position, world, kMaxRange));
      }
    const double t1 = now();
    for (const SrleRay& r : rays) nats += rayInformation(r, tree.model());
    const double t2 = now();
    pose_wall_s += wallNow() - wall0;
    std::vector<SrleRay> expanded;
    for (const SrleRay& r : rays) expanded.push_back(elementByElement(r));
    const double t3 = now();
    for (const SrleRay& r : expanded) check += rayInformation(r, tree.model());
    const double t4 = now();
    cast_s += t1 - t0;
    by_runs_s += t2 - t1;
    by_elements_s += t4 - t3;
    for (const SrleRay& r : rays) {
      runs += r.numRuns();
      elements += r.elements;
    }
  }
  if (std::fabs(check - nats) > 1e-6 * nats) std::fprintf(stderr, "warning: by runs %.9g nats, by elements %.9g\n", nats, check);
  return {runs / elements, by_elements_s / by_runs_s, (cast_s + by_runs_s) / poses * 1e3, pose_wall_s / poses * 1e3,
          nats / poses};
}

}  // namespace

int main() {
  bool all_met = true;
  for (double resolution : {0.2, 0.1}) {
    StreetDrive drive(resolution);
    while (drive.frames() < kFrames) drive.next();
    const Figures f = measure(drive.tree());
    std::printf("leaves_%.1f: %zu\n", resolution, drive.tree().getNumLeafNodes());
    std::printf("q_over_n_%.1f: %.4f\nsrle_speedup_%.1f: %.2f\npose_ms_%.1f: %.2f\npose_wall_ms_%.1f: %.2f\n", resolution,
                f.q_over_n, resolution, f.srle_speedup, resolution, f.pose_ms, resolution, f.pose_wall_ms);
    std::printf("nats_per_pose_%.1f: %.3f\n", resolution, f.nats_per_pose);
    const bool q_ok = resolution != 0.2 || f.q_over_n <= 0.2, speed_ok = f.srle_speedup >= 5.0, pose_ok = f.pose_ms <= 5.0;
    if (resolution == 0.2) std::printf("target q_over_n_0.2 <= 0.2: %s\n", q_ok ? "met" : "missed");
    std::printf("target srle_speedup_%.1f >= 5: %s\ntarget pose_ms_%.1f <= 5: %s\n", resolution,
                speed_ok ? "met" : "missed", resolution, pose_ok ? "met" : "missed");
    all_met = all_met && q_ok && speed_ok && pose_ok;
  }
  std::printf("all_targets: %s\n", all_met ? "met" : "missed");
  return 0;
}
