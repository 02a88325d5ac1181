#include "roam_sim/village_world.h"

#include "roam_sim/sim_classes.h"
#include "roam_sim/voxel_shapes.h"
#include "footprint.h"
#include "seeded_random.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

namespace roam {
namespace sim {

namespace {

using namespace village;

constexpr double kSlab = 0.4;           // [m] ground slab below z = 0: one brick layer at 0.05 m
constexpr double kTop = 12.0;           // [m] highest point of the world's box
constexpr double kMainHalfWidth = 3.0;  // [m] half width of the asphalt roads
constexpr double kDirtWidth = 3.0;      // [m]
constexpr double kPi = 3.14159265358979323846;

/// Builds the village: keeps the footprints used so far so that objects neither overlap
/// each other nor stand on a road or a hill.
class VillageBuilder {
 public:
  VillageBuilder(uint32_t seed, double size, const VillageOptions& options)
      : rng_(seed),
        half_(size / 2),
        world_(Eigen::Vector3d(-size / 2, -size / 2, -kSlab), Eigen::Vector3d(size / 2, size / 2, kTop),
               options.resolution),
        options_(options) {}

  VoxelWorld build() {
    roads();
    streetLights();
    if (options_.hills) hills();
    // One of each object first so every class is present, then the density-scaled rest.
    const double area = 4 * half_ * half_;
    struct Kind {
      std::function<bool()> place;
      int count;
    };
    const std::vector<Kind> kinds = {
        {[this] { return bleachers(); }, 1 + (area >= 1e4)},
        {[this] { return building(); }, std::max(2, static_cast<int>(area / 700))},
        {[this] { return car(); }, std::max(2, static_cast<int>(area / 900))},
        {[this] { return fence(); }, std::max(1, static_cast<int>(area / 2000))},
        {[this] { return tree(); }, std::max(3, static_cast<int>(area / 150))},
    };
    for (const Kind& k : kinds)
      if (!k.place()) throw std::runtime_error("makeVillage: no room for every kind of object; make the village larger");
    for (const Kind& k : kinds)
      for (int i = 1; i < k.count; ++i) k.place();
    world_.compact();
    return std::move(world_);
  }

 private:
  /// A random free footprint of the given half extents (clearance to everything else).
  bool findSpot(double half_x, double half_y, double clearance, Rect& r) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const double cx = rng_.uniform(-half_ + half_x + 0.5, half_ - half_x - 0.5);
      const double cy = rng_.uniform(-half_ + half_y + 0.5, half_ - half_y - 0.5);
      r = centred(cx, cy, half_x, half_y);
      if (std::none_of(used_.begin(), used_.end(), [&](const Rect& u) { return r.overlaps(u, clearance); })) {
        used_.push_back(r);
        return true;
      }
    }
    return false;
  }

  void roads() {
    fillCorners(world_, -half_, -half_, -kSlab, half_, half_, 0, kGrass);
    const std::vector<Rect> asphalt = {{-half_, -kMainHalfWidth, half_, kMainHalfWidth},
                                       {-kMainHalfWidth, -half_, kMainHalfWidth, half_}};
    for (const Rect& r : asphalt) fillCorners(world_, r.x0, r.y0, -kSlab, r.x1, r.y1, 0, kAsphalt);
    used_ = asphalt;
    // Dirt roads branch off an asphalt road towards the edge, 4 m apart from other roads.
    const int count = 1 + static_cast<int>(half_ / 30) + rng_.integer(0, 1);
    for (int placed = 0, attempt = 0; placed < count && attempt < 100; ++attempt) {
      const double offset = rng_.uniform(8, half_ - 4) * (rng_.chance(0.5) ? 1 : -1);
      const double side = rng_.chance(0.5) ? 1 : -1;
      const double lo = kMainHalfWidth, hi = half_;
      Rect r = rng_.chance(0.5) ? Rect{offset - kDirtWidth / 2, std::min(side * lo, side * hi), offset + kDirtWidth / 2,
                                       std::max(side * lo, side * hi)}
                                : Rect{std::min(side * lo, side * hi), offset - kDirtWidth / 2,
                                       std::max(side * lo, side * hi), offset + kDirtWidth / 2};
      // Shrink by a hair so that a road touching an asphalt edge does not count as overlapping it.
      const Rect inner{r.x0 + 0.01, r.y0 + 0.01, r.x1 - 0.01, r.y1 - 0.01};
      if (std::any_of(used_.begin() + 2, used_.end(), [&](const Rect& u) { return inner.overlaps(u, 4.0); })) continue;
      fillCorners(world_, r.x0, r.y0, -kSlab, r.x1, r.y1, 0, kDirtRoad);
      used_.push_back(r);
      roads_.push_back(r);
      ++placed;
    }
    if (roads_.empty()) throw std::runtime_error("makeVillage: no room for a dirt road; make the village larger");
  }

  /// Poles on both shoulders of the main road, arms reaching 1.4 m over it at 5 m height.
  void streetLights() {
    const double spacing = 15;
    for (double x = -half_ + spacing / 2; x < half_ - 1; x += spacing) {
      if (std::abs(x) < kMainHalfWidth + 3) continue;
      for (double side : {-1.0, 1.0}) {
        const double y = side * (kMainHalfWidth + 0.6);
        const Rect foot = centred(x, y, 0.1, 0.1);
        if (std::any_of(roads_.begin(), roads_.end(), [&](const Rect& r) { return foot.overlaps(r, 0.5); })) continue;
        fillCorners(world_, x - 0.08, y - 0.08, 0, x + 0.08, y + 0.08, 5.2, kStreetLight);
        fillCorners(world_, x - 0.05, y, 5.0, x + 0.05, y - side * 2.0, 5.1, kStreetLight);
        fillCorners(world_, x - 0.2, y - side * 1.6, 4.85, x + 0.2, y - side * 2.0, 5.0, kStreetLight);
        used_.push_back(centred(x, y, 0.2, 0.2));
      }
    }
  }

  /// Raised-cosine grass bumps; their discs stay clear of roads and objects.
  void hills() {
    const int count = std::max(1, static_cast<int>(4 * half_ * half_ / 2500));
    const double res = world_.resolution();
    for (int i = 0; i < count; ++i) {
      const double radius = rng_.uniform(6, 12);
      const double height = std::min(rng_.uniform(0.5, 1.5), 0.2 * radius);  // slope <= 0.2 * pi / 2
      Rect r;
      if (!findSpot(radius, radius, 1.0, r)) continue;
      const double cx = r.cx(), cy = r.cy();
      const Eigen::Vector3i a = world_.voxelIndex(Eigen::Vector3d(r.x0, r.y0, 0));
      const Eigen::Vector3i b = world_.voxelIndex(Eigen::Vector3d(r.x1, r.y1, 0));
      for (int ix = a.x(); ix <= b.x(); ++ix)
        for (int iy = a.y(); iy <= b.y(); ++iy) {
          const Eigen::Vector3d c = world_.voxelCentre(Eigen::Vector3i(ix, iy, 0));
          const double d = std::hypot(c.x() - cx, c.y() - cy);
          if (d >= radius) continue;
          const double h = height * 0.5 * (1 + std::cos(kPi * d / radius));
          if (h > res / 2) world_.fillBox(Eigen::Vector3d(c.x(), c.y(), 0), Eigen::Vector3d(c.x(), c.y(), h), kGrass);
        }
    }
  }

  bool building() {
    const double hx = rng_.uniform(3, 7), hy = rng_.uniform(3, 6), h = rng_.uniform(3, 9);
    Rect r;
    if (!findSpot(hx, hy, 2.0, r)) return false;
    fillCorners(world_, r.x0, r.y0, 0, r.x1, r.y1, h, kBuilding);
    // A stepped gable along the longer side on about half of the buildings.
    if (rng_.chance(0.5)) {
      const bool along_x = hx > hy;
      for (int step = 1; step <= 4; ++step) {
        const double in = 0.6 * step;
        const double z = h + 0.3 * step;
        if (along_x)
          fillCorners(world_, r.x0, r.y0 + in, z - 0.3, r.x1, r.y1 - in, z, kBuilding);
        else
          fillCorners(world_, r.x0 + in, r.y0, z - 0.3, r.x1 - in, r.y1, z, kBuilding);
      }
    }
    return true;
  }

  bool tree() {
    const double crown = rng_.uniform(1.0, 2.2), trunk = rng_.uniform(1.5, 3.0), trunk_r = rng_.uniform(0.12, 0.25);
    Rect r;
    if (!findSpot(crown, crown, 0.5, r)) return false;
    const Eigen::Vector2d c(r.cx(), r.cy());
    fillCylinderZ(world_, c, trunk_r, 0, trunk + crown, kTree);
    fillSphere(world_, Eigen::Vector3d(c.x(), c.y(), trunk + 0.8 * crown), crown, kTree);
    return true;
  }

  /// Wheels, body and cabin, along x or y.
  bool car() {
    const bool along_x = rng_.chance(0.5);
    const double hl = 2.1, hw = 0.9;
    Rect r;
    if (!findSpot(along_x ? hl : hw, along_x ? hw : hl, 1.0, r)) return false;
    const double cx = r.cx(), cy = r.cy();
    // Local (l along the car, w across it) to world.
    auto box = [&](double l0, double w0, double z0, double l1, double w1, double z1) {
      if (along_x)
        fillCorners(world_, cx + l0, cy + w0, z0, cx + l1, cy + w1, z1, kCar);
      else
        fillCorners(world_, cx + w0, cy + l0, z0, cx + w1, cy + l1, z1, kCar);
    };
    for (double l : {-1.35, 1.35})
      for (double w : {-hw + 0.15, hw - 0.15}) box(l - 0.3, w - 0.12, 0, l + 0.3, w + 0.12, 0.6);
    box(-hl, -hw, 0.3, hl, hw, 1.0);
    box(-1.3, -0.8, 1.0, 0.9, 0.8, 1.5);
    return true;
  }

  /// Posts every 2 m, two rails and pickets every 0.15 m.
  bool fence() {
    const bool along_x = rng_.chance(0.5);
    const double half_len = rng_.uniform(3, 10);
    Rect r;
    if (!findSpot(along_x ? half_len : 0.05, along_x ? 0.05 : half_len, 1.0, r)) return false;
    const double c = along_x ? r.cy() : r.cx();
    const double s0 = along_x ? r.x0 : r.y0, s1 = along_x ? r.x1 : r.y1;
    auto box = [&](double a0, double b0, double z0, double a1, double b1, double z1) {
      if (along_x)
        fillCorners(world_, a0, c + b0, z0, a1, c + b1, z1, kFence);
      else
        fillCorners(world_, c + b0, a0, z0, c + b1, a1, z1, kFence);
    };
    for (double s = s0; s <= s1 + 1e-9; s += 2.0) box(s - 0.05, -0.05, 0, s + 0.05, 0.05, 1.3);
    for (double z : {0.35, 0.95}) box(s0, 0.0, z, s1, 0.06, z + 0.1);
    for (double s = s0; s <= s1; s += 0.15) box(s, -0.06, 0.05, s + 0.06, 0.0, 1.15);
    return true;
  }

  /// Rising steps (0.8 m deep, 0.45 m high) facing one of the four directions.
  bool bleachers() {
    const int steps = rng_.integer(4, 6);
    const double half_width = rng_.uniform(4, 7.5), depth = 0.8 * steps;
    const int facing = rng_.integer(0, 3);  // +x, -x, +y, -y: the direction the seats face
    const bool along_x = facing >= 2;        // rows run along x when facing +/-y
    Rect r;
    if (!findSpot(along_x ? half_width : depth / 2, along_x ? depth / 2 : half_width, 2.0, r)) return false;
    for (int k = 0; k < steps; ++k) {
      const double top = 0.45 * (k + 1);
      // Step k spans [k, k+1) * 0.8 m measured from the front edge.
      const double a = 0.8 * k, b = 0.8 * (k + 1);
      switch (facing) {
        case 0: fillCorners(world_, r.x1 - b, r.y0, 0, r.x1 - a, r.y1, top, kBleachers); break;
        case 1: fillCorners(world_, r.x0 + a, r.y0, 0, r.x0 + b, r.y1, top, kBleachers); break;
        case 2: fillCorners(world_, r.x0, r.y1 - b, 0, r.x1, r.y1 - a, top, kBleachers); break;
        default: fillCorners(world_, r.x0, r.y0 + a, 0, r.x1, r.y0 + b, top, kBleachers); break;
      }
    }
    return true;
  }

  SeededRandom rng_;
  double half_;
  VoxelWorld world_;
  VillageOptions options_;
  std::vector<Rect> used_;   // footprints: roads, lights, hills, objects
  std::vector<Rect> roads_;  // dirt roads (the asphalt ones are known)
};

}  // namespace

VoxelWorld makeVillage(uint32_t seed, double size_m, const VillageOptions& options) {
  if (size_m < 40) throw std::invalid_argument("makeVillage: size_m must be at least 40 m");
  return VillageBuilder(seed, size_m, options).build();
}

}  // namespace sim
}  // namespace roam
