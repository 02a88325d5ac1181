#include "roam_sim/office_world.h"

#include "footprint.h"
#include "roam_sim/sim_classes.h"
#include "seeded_random.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace roam {
namespace sim {

namespace {

using namespace office;

constexpr double kSlab = 0.4;        // [m] floor and ceiling slabs: one brick layer at 0.05 m
constexpr double kHeight = 2.8;      // [m] floor to ceiling
constexpr double kThick = 0.2;       // [m] wall thickness
constexpr double kCorridor = 1.2;    // [m] corridor half width
constexpr double kPeriod = 14.4;     // [m] between corridors along x: two rows of rooms
constexpr double kMinDepth = 2.5;    // [m] shallowest row of rooms
constexpr double kLeafWidth = 0.9;   // [m] a door leaf; wider openings keep this leaf
constexpr double kDoorHeight = 2.1;  // [m]

/// A row of rooms: interior y in [y0, y1], doors on the y0 side (door_low) or the y1 side.
struct Row {
  double y0, y1;
  bool door_low;
};

class OfficeBuilder {
 public:
  OfficeBuilder(uint32_t seed, double size, const OfficeOptions& options)
      : door_width_(options.door_width),
        rng_(seed),
        half_(size / 2),
        world_(Eigen::Vector3d(-size / 2, -size / 2, -kSlab), Eigen::Vector3d(size / 2, size / 2, kHeight + kSlab),
               options.resolution) {
    fillCorners(world_, -half_, -half_, -kSlab, half_, half_, 0, kFloor);
    if (options.ceiling) fillCorners(world_, -half_, -half_, kHeight, half_, half_, kHeight + kSlab, kCeiling);
  }

  VoxelWorld build() {
    const double in = half_ - kThick;  // inner face of the outer walls
    wall(-half_, -half_, half_, -in);
    wall(-half_, in, half_, half_);
    wall(-half_, -half_, -in, half_);
    wall(in, -half_, half_, half_);

    std::vector<double> corridors = {0};
    for (double y = kPeriod; y + kCorridor + 2 * kThick + kMinDepth <= half_; y += kPeriod) {
      corridors.push_back(y);
      corridors.insert(corridors.begin(), -y);
    }
    for (double y : corridors) {
      const double w0 = y + kCorridor, w1 = w0 + kThick;  // the wall above; the one below mirrors it
      wall(-half_, w0, -kCorridor, w1);
      wall(kCorridor, w0, half_, w1);
      wall(-half_, 2 * y - w1, -kCorridor, 2 * y - w0);
      wall(kCorridor, 2 * y - w1, half_, 2 * y - w0);
    }
    // Rows: one below the first corridor, two back to back between corridors, one above the last.
    std::vector<Row> rows;
    const double edge = kCorridor + kThick;
    rows.push_back({-in, corridors.front() - edge, false});
    for (std::size_t i = 0; i + 1 < corridors.size(); ++i) {
      const double mid = (corridors[i] + corridors[i + 1]) / 2;
      wall(-in, mid - kThick / 2, -kCorridor, mid + kThick / 2);
      wall(kCorridor, mid - kThick / 2, in, mid + kThick / 2);
      rows.push_back({corridors[i] + edge, mid - kThick / 2, true});
      rows.push_back({mid + kThick / 2, corridors[i + 1] - edge, false});
    }
    rows.push_back({corridors.back() + edge, in, true});
    for (const Row& row : rows) {
      // The corridor along y at x = 0 crosses every row.
      wall(-edge, row.y0, -kCorridor, row.y1);
      wall(kCorridor, row.y0, edge, row.y1);
      rooms(row, edge, in);
      rooms(row, -in, -edge);
    }
    if (!tables_ || !chairs_ || !cabinets_) throw std::runtime_error("makeOffice: no room for furniture");
    world_.compact();
    return std::move(world_);
  }

 private:
  void wall(double x0, double y0, double x1, double y1) { fillCorners(world_, x0, y0, 0, x1, y1, kHeight, kWall); }

  /// Splits the row's x interval [a, b] into rooms 3.5-6 m wide separated by walls.
  void rooms(const Row& row, double a, double b) {
    double x = a;
    while (b - x > 0.5) {
      double w = rng_.uniform(3.5, 6.0);
      if (b - x - w < 3.5) w = b - x;  // the last room takes the rest rather than leave a sliver
      const double x1 = x + w;
      room(Rect{x, row.y0, x1, row.y1}, row.door_low);
      if (x1 < b) wall(x1, row.y0, x1 + kThick, row.y1);
      x = x1 + kThick;
    }
  }

  void room(const Rect& r, bool door_low) {
    const double wall_y0 = door_low ? r.y0 - kThick : r.y1, wall_y1 = wall_y0 + kThick;
    const double inward = door_low ? 1 : -1;
    const double door_face = door_low ? r.y0 : r.y1;
    const double dx = rng_.uniform(r.x0 + 0.3, std::max(r.x0 + 0.3, r.x1 - 0.3 - door_width_));
    fillCorners(world_, dx, wall_y0, 0, dx + door_width_, wall_y1, kDoorHeight, 0);
    // The leaf swung open into the room on its hinge at dx.
    fillCorners(world_, dx, door_face, 0, dx + 0.1, door_face + inward * kLeafWidth, kDoorHeight - 0.05, kDoor);
    std::vector<Rect> used = {door_low ? Rect{dx - 0.3, r.y0, dx + door_width_ + 0.3, r.y0 + 1.3}
                                       : Rect{dx - 0.3, r.y1 - 1.3, dx + door_width_ + 0.3, r.y1}};
    auto free = [&](const Rect& f, double clearance) {
      return f.x0 >= r.x0 && f.x1 <= r.x1 && f.y0 >= r.y0 && f.y1 <= r.y1 &&
             std::none_of(used.begin(), used.end(), [&](const Rect& u) { return f.overlaps(u, clearance); });
    };
    // Cabinets stand against the wall opposite the door.
    const int cabinets = rng_.integer(1, 2);
    for (int i = 0, attempt = 0; i < cabinets && attempt < 20; ++attempt) {
      const double w = rng_.uniform(0.8, 1.2), h = rng_.uniform(1.0, 2.0);
      const double x = rng_.uniform(r.x0, r.x1 - w);
      const Rect f = door_low ? Rect{x, r.y1 - 0.45, x + w, r.y1} : Rect{x, r.y0, x + w, r.y0 + 0.45};
      if (!free(f, 0.05)) continue;
      fillCorners(world_, f.x0, f.y0, 0, f.x1, f.y1, h, kCabinet);
      used.push_back(f);
      ++cabinets_;
      ++i;
    }
    table(r, used, free);
  }

  /// A table (top at 0.75 m on four legs) with 1-4 chairs at its long sides.
  template <typename Free>
  void table(const Rect& r, std::vector<Rect>& used, Free free) {
    const bool along_x = rng_.chance(0.5);
    const double hl = rng_.uniform(0.6, 0.9), hw = rng_.uniform(0.35, 0.45);
    const double hx = along_x ? hl : hw, hy = along_x ? hw : hl;
    for (int attempt = 0; attempt < 30; ++attempt) {
      const Rect t = centred(rng_.uniform(r.x0, r.x1), rng_.uniform(r.y0, r.y1), hx, hy);
      // Chairs need 0.6 m around the table.
      if (!free(Rect{t.x0 - 0.6, t.y0 - 0.6, t.x1 + 0.6, t.y1 + 0.6}, 0.1)) continue;
      fillCorners(world_, t.x0, t.y0, 0.70, t.x1, t.y1, 0.75, kTable);
      for (double x : {t.x0 + 0.05, t.x1 - 0.1})
        for (double y : {t.y0 + 0.05, t.y1 - 0.1}) fillCorners(world_, x, y, 0, x + 0.06, y + 0.06, 0.70, kTable);
      used.push_back(t);
      ++tables_;
      const int chairs = rng_.integer(1, 4);
      for (int i = 0; i < chairs; ++i) {
        const double side = i % 2 ? 1 : -1;          // which long side
        const double along = (i / 2 ? 0.5 : -0.5) * hl;  // where along it
        // Chair centre 0.15 m outside the table edge; (u, v) = along the side, away from the table.
        const double u = along, v = side * (hw + 0.15 + 0.225);
        chair(along_x ? t.cx() + u : t.cx() + v, along_x ? t.cy() + v : t.cy() + u, along_x ? 0 : side, along_x ? side : 0);
      }
      return;
    }
  }

  /// Seat 0.45 m square at 0.45 m on four legs, backrest on the side (bx, by) away from the table.
  void chair(double cx, double cy, double bx, double by) {
    const double h = 0.225;
    fillCorners(world_, cx - h, cy - h, 0.42, cx + h, cy + h, 0.47, kChair);
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        const double x = cx + sx * (h - 0.05), y = cy + sy * (h - 0.05);
        fillCorners(world_, x - 0.03, y - 0.03, 0, x + 0.03, y + 0.03, 0.42, kChair);
      }
    const double px = cx + bx * (h - 0.025), py = cy + by * (h - 0.025);
    const double ex = bx ? 0.03 : h, ey = by ? 0.03 : h;
    fillCorners(world_, px - ex, py - ey, 0.47, px + ex, py + ey, 0.95, kChair);
    ++chairs_;
  }

  double door_width_;
  SeededRandom rng_;
  double half_;
  VoxelWorld world_;
  int tables_ = 0, chairs_ = 0, cabinets_ = 0;  // to check that every class was placed
};

}  // namespace

VoxelWorld makeOffice(uint32_t seed, double size_m, const OfficeOptions& options) {
  if (size_m < 12) throw std::invalid_argument("makeOffice: size_m must be at least 12 m");
  if (!(options.door_width >= 0.5 && options.door_width <= 2.0))
    throw std::invalid_argument("makeOffice: door_width must be in [0.5, 2.0] m");
  return OfficeBuilder(seed, size_m, options).build();
}

}  // namespace sim
}  // namespace roam
