// Ray casting speed in the procedural village on one core: rays per second, pinhole
// depth frames per second and full RGB-D-semantic frames per second (roam::sim::render
// with noise and shading; 90 degree horizontal FoV, 10 m max range) against the
// simulator's targets (>= 30 Hz at 160x120 and >= 2 Hz at 640x480 per robot).
// Usage: bench_world_raycast [seed=1] [size_m=100]; prints `name: value` lines.
#include "roam_sim/rgbd_camera.h"
#include "roam_sim/village_world.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using roam::sim::VoxelWorld;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/// Unit ray directions of a pinhole camera looking along body x (y left, z up).
std::vector<Eigen::Vector3d> pixelRays(int width, int height, double hfov) {
  const double f = 0.5 * width / std::tan(hfov / 2);
  std::vector<Eigen::Vector3d> rays;
  rays.reserve(static_cast<std::size_t>(width) * height);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      rays.push_back(Eigen::Vector3d(f, -(u + 0.5 - width / 2.0), -(v + 0.5 - height / 2.0)).normalized());
  return rays;
}

/// Camera poses 0.5 m above the roads, a full turn of headings, tilted 10 degrees down.
std::vector<Eigen::Isometry3d> poses(double size) {
  std::vector<Eigen::Isometry3d> out;
  for (int i = 0; i < 16; ++i) {
    const double along = (i / 16.0 - 0.5) * 0.8 * size;
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = i % 2 ? Eigen::Vector3d(along, 1.5, 0.5) : Eigen::Vector3d(-1.5, along, 0.5);
    p.linear() = (Eigen::AngleAxisd(i * 2 * M_PI / 16, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitY()))
                     .toRotationMatrix();
    out.push_back(p);
  }
  return out;
}

/// Renders frames cycling through the poses for at least min_seconds; returns frames per second.
double framesPerSecond(const VoxelWorld& world, const std::vector<Eigen::Vector3d>& rays,
                       const std::vector<Eigen::Isometry3d>& cams, double min_seconds, double* hit_fraction) {
  std::vector<float> depth(rays.size());
  std::size_t frames = 0, hits = 0;
  const Clock::time_point start = Clock::now();
  while (frames < cams.size() || seconds(start, Clock::now()) < min_seconds) {
    const Eigen::Isometry3d& cam = cams[frames % cams.size()];
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const roam::sim::RayHit h = world.castRay(cam.translation(), cam.linear() * rays[i], 10.0);
      depth[i] = static_cast<float>(h.range);
      hits += h.hit();
    }
    ++frames;
  }
  const double elapsed = seconds(start, Clock::now());
  *hit_fraction = static_cast<double>(hits) / (frames * rays.size());
  return frames / elapsed;
}

/// Full camera frames (roam::sim::render: ray casting, range noise, misclassification,
/// shaded RGB) per second from the same poses, for at least min_seconds.
double renderedFramesPerSecond(const VoxelWorld& world, int width, int height, const std::vector<Eigen::Isometry3d>& cams,
                               double min_seconds) {
  const roam::sim::CameraModel camera = roam::sim::CameraModel::fromHorizontalFov(width, height, M_PI / 2, 10.0, 10.0);
  roam::sim::Appearance look;
  for (uint16_t id = 1; id <= 9; ++id)
    look.classes.push_back({id, {{static_cast<uint8_t>(25 * id), static_cast<uint8_t>(200 - 15 * id), 90}}});
  const roam::sim::RenderNoise noise;  // 0.1 m, 5% misclassification
  std::size_t frames = 0;
  const Clock::time_point start = Clock::now();
  while (frames < cams.size() || seconds(start, Clock::now()) < min_seconds) {
    const Eigen::Isometry3d optical = cams[frames % cams.size()] * roam::sim::cameraBodyToOptical();
    roam::sim::render(world, camera, optical, {}, look, noise, frames);
    ++frames;
  }
  return frames / seconds(start, Clock::now());
}

}  // namespace

int main(int argc, char** argv) {
  const unsigned seed = argc > 1 ? static_cast<unsigned>(std::atoi(argv[1])) : 1;
  const double size = argc > 2 ? std::atof(argv[2]) : 100.0;
  const Clock::time_point t0 = Clock::now();
  const VoxelWorld world = roam::sim::makeVillage(seed, size);
  std::printf("village_size_m: %g\nvillage_seed: %u\n", size, seed);
  std::printf("village_build_s: %.3f\n", seconds(t0, Clock::now()));
  std::printf("solid_voxels: %zu\ndense_bricks: %zu\nworld_memory_mib: %.1f\n", world.solidVoxelCount(),
              world.denseBrickCount(), world.memoryBytes() / double(1 << 20));

  const std::vector<Eigen::Isometry3d> cams = poses(size);
  bool all_met = true;
  const struct {
    int w, h;
    double target_hz;
  } cases[] = {{160, 120, 30.0}, {640, 480, 2.0}};
  for (const auto& c : cases) {
    double hit_fraction = 0;
    const double fps = framesPerSecond(world, pixelRays(c.w, c.h, M_PI / 2), cams, 2.0, &hit_fraction);
    const bool met = fps >= c.target_hz;
    all_met = all_met && met;
    std::printf("camera_%dx%d_hz: %.1f\n", c.w, c.h, fps);
    std::printf("camera_%dx%d_rays_per_s: %.0f\n", c.w, c.h, fps * c.w * c.h);
    std::printf("camera_%dx%d_hit_fraction: %.3f\n", c.w, c.h, hit_fraction);
    std::printf("camera_%dx%d_target_hz: %.0f (%s)\n", c.w, c.h, c.target_hz, met ? "met" : "missed");
    // The whole RGB-D-semantic frame, as roam/SimRobot publishes it.
    const double rendered = renderedFramesPerSecond(world, c.w, c.h, cams, 2.0);
    const bool rendered_met = rendered >= c.target_hz;
    all_met = all_met && rendered_met;
    std::printf("rendered_%dx%d_hz: %.1f\n", c.w, c.h, rendered);
    std::printf("rendered_%dx%d_target_hz: %.0f (%s)\n", c.w, c.h, c.target_hz, rendered_met ? "met" : "missed");
  }
  std::printf("targets: %s\n", all_met ? "met" : "missed");
  return all_met ? 0 : 1;
}
