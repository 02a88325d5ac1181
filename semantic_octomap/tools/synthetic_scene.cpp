#include "tools/synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roam {
namespace synthetic {

// --- Scene ---------------------------------------------------------------------------

Hit Scene::castRay(const point3d& origin, const point3d& direction) const {
  const double inverse[3] = {1.0 / direction.x(), 1.0 / direction.y(), 1.0 / direction.z()};
  Hit nearest;
  for (const Box& box : boxes) {
    double enter = 0.0, leave = nearest.range;
    int enter_axis = -1;
    for (int axis = 0; axis < 3 && enter <= leave; ++axis) {
      const double t0 = (box.lo(axis) - origin(axis)) * inverse[axis];
      const double t1 = (box.hi(axis) - origin(axis)) * inverse[axis];
      const double near = std::min(t0, t1);
      if (near > enter) {  // enter = max(enter, near), remembering the face
        enter = near;
        enter_axis = axis;
      }
      leave = std::min(leave, std::max(t0, t1));
    }
    if (enter <= leave && enter < nearest.range) nearest = {enter, box.class_id, enter_axis};
  }
  return nearest;
}

uint16_t Scene::classAt(const point3d& p) const {
  for (const Box& box : boxes)
    if (box.contains(p)) return box.class_id;
  return 0;
}

// --- Camera --------------------------------------------------------------------------

CameraPose CameraPose::fromYawPitch(const point3d& position, double yaw, double pitch) {
  const double c = std::cos(yaw), s = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  CameraPose pose;
  pose.position = position;
  pose.forward = point3d(cp * c, cp * s, -sp);
  pose.right = point3d(s, -c, 0);
  pose.down = point3d(-sp * c, -sp * s, -cp);  // forward x right
  return pose;
}

CameraPose CameraPose::fromRotation(const point3d& position, const std::array<double, 9>& R) {
  CameraPose pose;
  pose.position = position;
  pose.right = point3d(R[0], R[3], R[6]);
  pose.down = point3d(R[1], R[4], R[7]);
  pose.forward = point3d(R[2], R[5], R[8]);
  return pose;
}

point3d CameraPose::pixelRay(const Intrinsics& camera, int u, int v) const {
  const double x = (u - camera.cx) / camera.fx, y = (v - camera.cy) / camera.fy;
  // Term order as bench_mapping always had it, so its stream stays bit for bit the same.
  return (forward + right * x + down * y).normalized();
}

// --- Rendering -----------------------------------------------------------------------

uint16_t otherClass(uint16_t class_id, const std::vector<uint16_t>& classes, std::mt19937& rng) {
  const int n = static_cast<int>(classes.size());
  if (n < 2) throw std::invalid_argument("otherClass: needs at least two classes");
  const auto it = std::find(classes.begin(), classes.end(), class_id);
  if (it == classes.end()) return classes[std::uniform_int_distribution<int>(0, n - 1)(rng)];
  std::uniform_int_distribution<int> offset(1, n - 1);
  return classes[(static_cast<int>(it - classes.begin()) + offset(rng)) % n];
}

namespace {

// Light from above and one side: floors and table tops brightest, walls by facing.
double shading(int axis) {
  switch (axis) {
    case 0: return 0.80;
    case 1: return 0.65;
    default: return 1.0;
  }
}

Rgb colourOf(const std::vector<SemanticClass>& colours, uint16_t class_id) {
  for (const SemanticClass& c : colours)
    if (c.id == class_id) return c.colour;
  return {128, 128, 128};
}

}  // namespace

Rendering render(const Scene& scene, const Intrinsics& camera, const CameraPose& pose, const RenderOptions& options,
                 std::mt19937& rng) {
  if (camera.width <= 0 || camera.height <= 0 || !(camera.fx > 0) || !(camera.fy > 0))
    throw std::invalid_argument("render: image size and focal lengths must be positive");
  if (options.noise.mislabel_rate > 0 && options.noise.classes.size() < 2)
    throw std::invalid_argument("render: label noise needs at least two classes");
  // Fresh distributions per frame: the stream depends on the generator's state only.
  std::normal_distribution<double> range_noise(0.0, options.noise.range_sigma);
  std::bernoulli_distribution mislabel(options.noise.mislabel_rate);
  const bool noisy_range = options.noise.range_sigma > 0, noisy_labels = options.noise.mislabel_rate > 0;
  const bool colour = !options.colours.empty();

  Rendering out;
  out.width = camera.width;
  out.height = camera.height;
  const size_t pixels = static_cast<size_t>(camera.width) * camera.height;
  out.range.assign(pixels, 0.0f);
  out.depth.assign(pixels, 0.0f);
  out.labels.assign(pixels, 0);
  out.true_labels.assign(pixels, 0);
  if (colour) out.rgb.assign(3 * pixels, 0);

  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u) {
      const point3d direction = pose.pixelRay(camera, u, v);
      const Hit hit = scene.castRay(pose.position, direction);
      if (!(hit.range <= options.max_range)) continue;  // no return
      double range = hit.range;
      if (noisy_range) range += range_noise(rng);
      range = std::max(range, 1e-3);  // a return is in front of the camera
      uint16_t label = hit.class_id;
      if (noisy_labels && mislabel(rng)) label = otherClass(hit.class_id, options.noise.classes, rng);

      const size_t i = out.index(u, v);
      const double x = (u - camera.cx) / camera.fx, y = (v - camera.cy) / camera.fy;
      out.range[i] = static_cast<float>(range);
      out.depth[i] = static_cast<float>(range / std::sqrt(x * x + y * y + 1.0));
      out.labels[i] = label;
      out.true_labels[i] = hit.class_id;
      if (colour) {
        const Rgb c = colourOf(options.colours, hit.class_id);
        const double k = shading(hit.axis);
        out.rgb[3 * i + 0] = static_cast<uint8_t>(std::lround(c.r * k));
        out.rgb[3 * i + 1] = static_cast<uint8_t>(std::lround(c.g * k));
        out.rgb[3 * i + 2] = static_cast<uint8_t>(std::lround(c.b * k));
      }
    }
  return out;
}

// --- The street ----------------------------------------------------------------------

namespace street {

ClassPalette palette() {
  return ClassPalette({{kRoad, "road", {128, 64, 128}},
                       {kSidewalk, "sidewalk", {244, 35, 232}},
                       {kBuilding, "building", {70, 70, 70}},
                       {kCar, "car", {0, 0, 142}},
                       {kVegetation, "vegetation", {107, 142, 35}},
                       {kPole, "pole", {153, 153, 153}}});
}

std::vector<uint16_t> classIds() { return {kRoad, kSidewalk, kBuilding, kCar, kVegetation, kPole}; }

// Narrow enough that most of the image lies within a 10 m range, as for an RGB-D
// camera. Sky and the far end give the clipped rays.
Scene makeScene() {
  Scene scene;
  std::vector<Box>& street = scene.boxes;
  street = {{{-10, -3, -0.2f}, {12, 3, 0}, kRoad},
            {{-10, 3, -0.2f}, {12, 5, 0.15f}, kSidewalk},
            {{-10, -5, -0.2f}, {12, -3, 0.15f}, kSidewalk},
            {{12, -11, 0}, {18, 11, 9}, kBuilding}};
  for (int i = 0; i < 5; ++i) {
    const float x = -10.0f + 8.0f * i;
    const float left_height = 6.0f + 3.0f * (i % 3), right_height = 7.0f + 2.5f * ((i + 1) % 3);
    street.push_back({{x, 5, 0}, {x + 7.5f, 11, left_height}, kBuilding});
    street.push_back({{x + 1.0f, -11, 0}, {x + 8.0f, -5, right_height}, kBuilding});
  }
  for (int i = 0; i < 4; ++i) {
    const float x = 1.0f + 5.0f * i;
    const float y = i % 2 ? 1.4f : -3.0f;  // parked on alternating sides
    street.push_back({{x, y, 0}, {x + 4.2f, y + 1.6f, 1.5f}, kCar});
  }
  for (int i = 0; i < 6; ++i) {
    const float x = 2.0f + 4.0f * i;
    const float y = i % 2 ? 4.0f : -4.0f;
    street.push_back({{x - 0.15f, y - 0.15f, 0}, {x + 0.15f, y + 0.15f, 2.2f}, kVegetation});  // trunk
    street.push_back({{x - 0.9f, y - 0.9f, 2.2f}, {x + 0.9f, y + 0.9f, 4.0f}, kVegetation});   // crown
    street.push_back({{x + 2.0f, -y * 0.85f - 0.1f, 0}, {x + 2.2f, -y * 0.85f + 0.1f, 4.5f}, kPole});
  }
  return scene;
}

Intrinsics camera() { return {640, 480, 525.0, 525.0, 319.5, 239.5}; }

}  // namespace street

// --- The office room -----------------------------------------------------------------

namespace office {

ClassPalette palette() {
  return ClassPalette({{kFloor, "floor", {140, 120, 100}},
                       {kWall, "wall", {175, 190, 215}},
                       {kCeiling, "ceiling", {245, 235, 200}},
                       {kDoor, "door", {150, 80, 30}},
                       {kTable, "table", {235, 160, 40}},
                       {kChair, "chair", {40, 110, 225}},
                       {kCabinet, "cabinet", {60, 170, 80}}});
}

std::vector<uint16_t> classIds() { return {kFloor, kWall, kCeiling, kDoor, kTable, kChair, kCabinet}; }

namespace {

// Four square legs of side `side` under the rectangle [lo, hi] (x, y), from the floor
// up to height `top`, inset by `inset` from its corners.
void addLegs(std::vector<Box>& boxes, float x0, float y0, float x1, float y1, float top, float side, float inset,
             uint16_t class_id) {
  for (float x : {x0 + inset, x1 - inset - side})
    for (float y : {y0 + inset, y1 - inset - side}) boxes.push_back({{x, y, 0}, {x + side, y + side, top}, class_id});
}

// A chair whose seat covers [x0, x1] x [y0, y1]; the backrest stands on the side
// `back` (0: -x, 1: +x, 2: -y, 3: +y).
void addChair(std::vector<Box>& boxes, float x0, float y0, float x1, float y1, int back) {
  constexpr float kSeatLo = 0.42f, kSeatHi = 0.47f, kBackTop = 0.9f, kBackDepth = 0.05f;
  boxes.push_back({{x0, y0, kSeatLo}, {x1, y1, kSeatHi}, kChair});
  point3d lo(x0, y0, kSeatHi), hi(x1, y1, kBackTop);
  switch (back) {
    case 0: hi.x() = x0 + kBackDepth; break;
    case 1: lo.x() = x1 - kBackDepth; break;
    case 2: hi.y() = y0 + kBackDepth; break;
    default: lo.y() = y1 - kBackDepth; break;
  }
  boxes.push_back({lo, hi, kChair});
  addLegs(boxes, x0, y0, x1, y1, kSeatLo, 0.04f, 0.02f, kChair);
}

}  // namespace

Scene makeScene() {
  constexpr float X = kHalfX, Y = kHalfY, H = kHeight, T = kWallThickness;
  Scene scene;
  std::vector<Box>& b = scene.boxes;
  // Furniture and the door first: where they touch a wall or the floor, they win.
  b.push_back({{0.8f, Y - 0.04f, 0}, {1.8f, Y, 2.0f}, kDoor});  // a door leaf in the +y wall
  b.push_back({kTableLo, kTableHi, kTable});
  addLegs(b, kTableLo.x(), kTableLo.y(), kTableHi.x(), kTableHi.y(), kTableLo.z(), 0.06f, 0.04f, kTable);
  addChair(b, -1.85f, 0.15f, -1.4f, 0.6f, 2);   // in front of the table, facing it
  addChair(b, -2.85f, 0.95f, -2.4f, 1.4f, 0);   // at its -x end
  b.push_back({kCabinetLo, kCabinetHi, kCabinet});
  b.push_back({{-X - T, -Y - T, -T}, {X + T, Y + T, 0}, kFloor});
  b.push_back({{-X - T, -Y - T, H}, {X + T, Y + T, H + T}, kCeiling});
  b.push_back({{X, -Y - T, 0}, {X + T, Y + T, H}, kWall});
  b.push_back({{-X - T, -Y - T, 0}, {-X, Y + T, H}, kWall});
  b.push_back({{-X, Y, 0}, {X, Y + T, H}, kWall});
  b.push_back({{-X, -Y - T, 0}, {X, -Y, H}, kWall});
  return scene;
}

}  // namespace office

}  // namespace synthetic
}  // namespace roam
