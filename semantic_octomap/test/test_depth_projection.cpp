// projectDepthLabels: back-projection maths, encodings, byte order, decimation,
// missing and far depths, colours, row padding and argument checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "semantic_octomap/depth_projection.h"

namespace roam {
namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

// Off-centre and non-square, so swapping fx / fy or cx / cy changes every point.
PinholeCamera testCamera(int width = 640, int height = 480) {
  PinholeCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = 500.0;
  camera.fy = 450.0;
  camera.cx = 310.2;
  camera.cy = 245.7;
  return camera;
}

// Image memory laid out as sensor_msgs/Image: pixels start zero, row padding holds
// 0xEE so a reader that ignores step reads garbage.
class TestImage {
 public:
  TestImage(int width, int height, size_t bytes_per_pixel, bool big_endian = false, size_t padding = 0)
      : width_(width),
        bytes_per_pixel_(bytes_per_pixel),
        step_(width * bytes_per_pixel + padding),
        big_endian_(big_endian),
        data_(step_ * height, 0xEE) {
    for (int v = 0; v < height; ++v)
      for (size_t b = 0; b < width * bytes_per_pixel; ++b) data_[v * step_ + b] = 0;
  }

  void set8(int u, int v, uint8_t value) { at(u, v)[0] = value; }
  void set16(int u, int v, uint16_t value) { put(at(u, v), value, 2); }
  void setFloat(int u, int v, float value) {
    uint32_t bits;
    std::memcpy(&bits, &value, 4);
    put(at(u, v), bits, 4);
  }
  void setBytes3(int u, int v, uint8_t a, uint8_t b, uint8_t c) {
    uint8_t* p = at(u, v);
    p[0] = a;
    p[1] = b;
    p[2] = c;
  }

  ImageView view() const {
    ImageView view;
    view.data = data_.data();
    view.width = width_;
    view.height = static_cast<int>(data_.size() / step_);
    view.step = step_;
    view.big_endian = big_endian_;
    view.size = data_.size();
    return view;
  }

 private:
  uint8_t* at(int u, int v) { return &data_[v * step_ + u * bytes_per_pixel_]; }
  void put(uint8_t* p, uint32_t value, int bytes) {
    for (int i = 0; i < bytes; ++i) {
      const int shift = 8 * (big_endian_ ? bytes - 1 - i : i);
      p[i] = static_cast<uint8_t>(value >> shift);
    }
  }

  int width_;
  size_t bytes_per_pixel_;
  size_t step_;
  bool big_endian_;
  std::vector<uint8_t> data_;
};

// A depth + label image pair of one camera, filled per pixel by functions of (u, v).
struct Scene {
  PinholeCamera camera;
  std::function<float(int, int)> depth_m;  // metres; written as round(mm) for 16UC1
  std::function<uint16_t(int, int)> label;

  TestImage depthImage(DepthEncoding encoding, bool big_endian = false, size_t padding = 0) const {
    const bool mm = encoding == DepthEncoding::kMillimetres16;
    TestImage image(camera.width, camera.height, mm ? 2 : 4, big_endian, padding);
    for (int v = 0; v < camera.height; ++v)
      for (int u = 0; u < camera.width; ++u) {
        const float d = depth_m(u, v);
        if (mm)
          image.set16(u, v, std::isfinite(d) && d > 0.0f ? static_cast<uint16_t>(std::lround(d * 1000.0)) : 0);
        else
          image.setFloat(u, v, d);
      }
    return image;
  }
  TestImage labelImage(LabelEncoding encoding, bool big_endian = false, size_t padding = 0) const {
    const bool mono8 = encoding == LabelEncoding::kMono8;
    TestImage image(camera.width, camera.height, mono8 ? 1 : 2, big_endian, padding);
    for (int v = 0; v < camera.height; ++v)
      for (int u = 0; u < camera.width; ++u)
        mono8 ? image.set8(u, v, static_cast<uint8_t>(label(u, v))) : image.set16(u, v, label(u, v));
    return image;
  }
};

// Every used pixel is accounted for exactly once, and the cloud holds what the report says.
void expectConsistent(const ProjectionReport& r, const LabelledCloud& cloud) {
  EXPECT_EQ(r.pixels_used, r.points + r.free_labels + r.missing_depth + r.beyond_max_range);
  EXPECT_EQ(cloud.size(), r.points + r.free_labels + r.free_rays);
  EXPECT_EQ(cloud.labels.size(), cloud.size());
}

LabelledCloud project(const Scene& scene, const TestImage& depth, DepthEncoding depth_encoding,
                      const TestImage& labels, LabelEncoding label_encoding, const DepthProjectionOptions& options,
                      ProjectionReport* report, const TestImage* rgb = nullptr,
                      ColourEncoding colour_encoding = ColourEncoding::kRgb8) {
  const ImageView rgb_view = rgb ? rgb->view() : ImageView{};
  ProjectionReport r;
  LabelledCloud cloud = projectDepthLabels(scene.camera, depth.view(), depth_encoding, labels.view(), label_encoding,
                                           rgb ? &rgb_view : nullptr, colour_encoding, options, &r);
  expectConsistent(r, cloud);
  if (report) *report = r;
  return cloud;
}

void expectPointNear(const octomap::point3d& p, double x, double y, double z, double tolerance = 1e-5) {
  EXPECT_NEAR(p.x(), x, tolerance);
  EXPECT_NEAR(p.y(), y, tolerance);
  EXPECT_NEAR(p.z(), z, tolerance);
}

// p lies on the ray of pixel (u, v): projecting it forward gives the pixel back.
void expectOnPixelRay(const PinholeCamera& c, const octomap::point3d& p, int u, int v) {
  ASSERT_GT(p.z(), 0.0f);
  EXPECT_NEAR(c.fx * p.x() / p.z() + c.cx, u, 1e-3) << "pixel (" << u << ", " << v << ")";
  EXPECT_NEAR(c.fy * p.y() / p.z() + c.cy, v, 1e-3) << "pixel (" << u << ", " << v << ")";
}

// Runs f and expects std::invalid_argument whose message contains `part`.
void expectInvalid(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning '" << part << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << "message: " << e.what();
  }
}

TEST(DepthProjection, HandComputedPoints) {
  Scene scene{testCamera(), [](int, int) { return 2.0f; }, [](int, int) { return uint16_t{7}; }};
  TestImage depth = scene.depthImage(DepthEncoding::kMetres32);
  depth.setFloat(639, 479, 1.5f);
  depth.setFloat(310, 245, 4.0f);
  depth.setFloat(100, 400, 0.75f);
  const TestImage labels = scene.labelImage(LabelEncoding::kMono16);
  ProjectionReport r;
  const LabelledCloud cloud = project(scene, depth, DepthEncoding::kMetres32, labels, LabelEncoding::kMono16, {}, &r);
  ASSERT_EQ(cloud.size(), 640u * 480u);
  EXPECT_EQ(r.points, 640u * 480u);
  auto point = [&](int u, int v) { return cloud.points[v * 640 + u]; };
  // x = (u - 310.2) d / 500, y = (v - 245.7) d / 450, z = d.
  expectPointNear(point(0, 0), -1.2408, -1.092, 2.0);
  expectPointNear(point(639, 479), 0.9864, 0.7776667, 1.5);
  expectPointNear(point(310, 245), -0.0016, -0.0062222, 4.0);
  expectPointNear(point(100, 400), -0.3153, 0.2571667, 0.75);
  expectPointNear(point(639, 0), 1.3152, -1.092, 2.0);
  EXPECT_EQ(cloud.labels[245 * 640 + 310], 7);
  EXPECT_TRUE(cloud.colours.empty());
}

TEST(DepthProjection, MillimetresAndMetresGiveTheSamePoints) {
  const Scene scene{testCamera(64, 48), [](int u, int v) { return (500 + 37 * u + 11 * v) / 1000.0f; },
                    [](int u, int v) { return static_cast<uint16_t>(1 + u % 5 + v % 3); }};
  const TestImage labels = scene.labelImage(LabelEncoding::kMono16);
  const LabelledCloud mm = project(scene, scene.depthImage(DepthEncoding::kMillimetres16),
                                   DepthEncoding::kMillimetres16, labels, LabelEncoding::kMono16, {}, nullptr);
  const LabelledCloud m = project(scene, scene.depthImage(DepthEncoding::kMetres32), DepthEncoding::kMetres32, labels,
                                  LabelEncoding::kMono16, {}, nullptr);
  ASSERT_EQ(mm.size(), 64u * 48u);
  ASSERT_EQ(m.size(), mm.size());
  for (size_t i = 0; i < m.size(); ++i) {
    EXPECT_FLOAT_EQ(mm.points[i].x(), m.points[i].x());
    EXPECT_FLOAT_EQ(mm.points[i].y(), m.points[i].y());
    EXPECT_FLOAT_EQ(mm.points[i].z(), m.points[i].z());
  }
  EXPECT_EQ(mm.labels, m.labels);
  // Pixel (3, 2): 500 + 111 + 22 = 633 mm.
  EXPECT_FLOAT_EQ(mm.points[2 * 64 + 3].z(), 0.633f);
}

TEST(DepthProjection, BigEndianPixels) {
  // 0x0102 mm and label 0x0103 read byte-swapped would be 513 mm and label 769.
  const Scene scene{testCamera(8, 6), [](int u, int v) { return (0x0102 + 7 * u + 300 * v) / 1000.0f; },
                    [](int u, int v) { return static_cast<uint16_t>(0x0103 + u + 16 * v); }};
  for (DepthEncoding encoding : {DepthEncoding::kMillimetres16, DepthEncoding::kMetres32}) {
    const LabelledCloud little = project(scene, scene.depthImage(encoding, false), encoding,
                                         scene.labelImage(LabelEncoding::kMono16, false), LabelEncoding::kMono16, {},
                                         nullptr);
    const LabelledCloud big = project(scene, scene.depthImage(encoding, true), encoding,
                                      scene.labelImage(LabelEncoding::kMono16, true), LabelEncoding::kMono16, {},
                                      nullptr);
    ASSERT_EQ(big.size(), 48u);
    ASSERT_EQ(little.size(), 48u);
    for (size_t i = 0; i < big.size(); ++i) EXPECT_EQ(big.points[i], little.points[i]);
    EXPECT_EQ(big.labels, little.labels);
    EXPECT_FLOAT_EQ(big.points[0].z(), 0.258f);
    EXPECT_EQ(big.labels[0], 0x0103);
    EXPECT_EQ(big.labels[47], 0x0103 + 7 + 16 * 5);
  }
}

TEST(DepthProjection, DecimationPicksEveryNthPixel) {
  // 37 x 23 does not divide by 4: the last used column is 36, the last row 20.
  const Scene scene{testCamera(37, 23), [](int u, int v) { return 1.0f + 0.01f * u + 0.02f * v; },
                    [](int u, int v) { return static_cast<uint16_t>(100 * v + u + 1); }};
  const TestImage depth = scene.depthImage(DepthEncoding::kMetres32);
  const TestImage labels = scene.labelImage(LabelEncoding::kMono16);
  DepthProjectionOptions options;
  options.decimation = 4;
  ProjectionReport r;
  const LabelledCloud cloud =
      project(scene, depth, DepthEncoding::kMetres32, labels, LabelEncoding::kMono16, options, &r);
  EXPECT_EQ(r.pixels_used, 10u * 6u);
  ASSERT_EQ(cloud.size(), 10u * 6u);
  size_t i = 0;
  for (int v = 0; v <= 20; v += 4)
    for (int u = 0; u <= 36; u += 4, ++i) {
      EXPECT_EQ(cloud.labels[i], 100 * v + u + 1) << "point " << i;
      EXPECT_FLOAT_EQ(cloud.points[i].z(), scene.depth_m(u, v));
      expectOnPixelRay(scene.camera, cloud.points[i], u, v);
    }

  options.decimation = 1;
  EXPECT_EQ(project(scene, depth, DepthEncoding::kMetres32, labels, LabelEncoding::kMono16, options, &r).size(),
            37u * 23u);
  options.decimation = 50;  // only pixel (0, 0)
  const LabelledCloud single =
      project(scene, depth, DepthEncoding::kMetres32, labels, LabelEncoding::kMono16, options, &r);
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single.labels[0], 1);
}

// Pixels (1, 0) .. (4, 0) have no depth (0, NaN, inf, -1 m); the rest 2 m.
Scene missingDepthScene() {
  return Scene{testCamera(6, 3),
               [](int u, int v) {
                 if (v != 0) return 2.0f;
                 switch (u) {
                   case 1: return 0.0f;
                   case 2: return kNaN;
                   case 3: return kInf;
                   case 4: return -1.0f;
                   default: return 2.0f;
                 }
               },
               [](int u, int v) { return static_cast<uint16_t>(10 + u + 6 * v); }};
}

TEST(DepthProjection, MissingDepthIsSkipped) {
  const Scene scene = missingDepthScene();
  const TestImage labels = scene.labelImage(LabelEncoding::kMono16);
  ProjectionReport r;
  const LabelledCloud cloud = project(scene, scene.depthImage(DepthEncoding::kMetres32), DepthEncoding::kMetres32,
                                      labels, LabelEncoding::kMono16, {}, &r);
  EXPECT_EQ(r.missing_depth, 4u);
  EXPECT_EQ(r.free_rays, 0u);
  EXPECT_EQ(r.points, 14u);
  ASSERT_EQ(cloud.size(), 14u);
  EXPECT_EQ(cloud.labels[0], 10);  // (0, 0)
  EXPECT_EQ(cloud.labels[1], 15);  // (5, 0): (1..4, 0) are gone
  for (uint16_t l : cloud.labels) EXPECT_NE(l, kFreeClassId);

  // 16UC1 only has 0 for "no depth".
  const LabelledCloud mm = project(scene, scene.depthImage(DepthEncoding::kMillimetres16),
                                   DepthEncoding::kMillimetres16, labels, LabelEncoding::kMono16, {}, &r);
  EXPECT_EQ(r.missing_depth, 4u);
  EXPECT_EQ(mm.labels, cloud.labels);
}

TEST(DepthProjection, MissingDepthBecomesFreeRay) {
  const Scene scene = missingDepthScene();
  DepthProjectionOptions options;
  options.max_range = 7.5;
  options.missing_depth = MissingDepth::kFreeRay;
  for (DepthEncoding encoding : {DepthEncoding::kMetres32, DepthEncoding::kMillimetres16}) {
    ProjectionReport r;
    const LabelledCloud cloud = project(scene, scene.depthImage(encoding), encoding,
                                        scene.labelImage(LabelEncoding::kMono16), LabelEncoding::kMono16, options, &r);
    EXPECT_EQ(r.missing_depth, 4u);
    EXPECT_EQ(r.free_rays, 4u);
    EXPECT_EQ(r.points, 14u);
    ASSERT_EQ(cloud.size(), 18u);  // one point per pixel, in pixel order
    for (int u = 1; u <= 4; ++u) {
      const octomap::point3d& p = cloud.points[u];
      EXPECT_EQ(cloud.labels[u], kFreeClassId);
      EXPECT_NEAR(p.norm(), 7.5, 1e-5);
      expectOnPixelRay(scene.camera, p, u, 0);
    }
    // Pixel (1, 0) by hand: ray (-309.2 / 500, -245.7 / 450, 1) scaled to length 7.5.
    const double x = -309.2 / 500, y = -245.7 / 450, s = 7.5 / std::sqrt(x * x + y * y + 1);
    expectPointNear(cloud.points[1], x * s, y * s, s);
    EXPECT_EQ(cloud.labels[5], 15);
    EXPECT_FLOAT_EQ(cloud.points[5].z(), 2.0f);
  }
}

// Pixel (0, 0) sits where the ray is 1.2973 times longer than its depth; (310, 246)
// is on the axis, so range ~ depth there.
Scene farScene(float corner_depth, float centre_depth) {
  return Scene{testCamera(),
               [=](int u, int v) {
                 if (u == 0 && v == 0) return corner_depth;
                 if (u == 310 && v == 246) return centre_depth;
                 return 1.0f;
               },
               [](int, int) { return uint16_t{3}; }};
}

TEST(DepthProjection, BeyondMaxRangeUsesEuclideanRange) {
  // Corner: z = 4.5 but range 4.5 * 1.2973 = 5.84 > 5. Centre: 4.9 < 5 is kept, 5.2 not.
  for (float centre : {4.9f, 5.2f}) {
    const Scene scene = farScene(4.5f, centre);
    const TestImage depth = scene.depthImage(DepthEncoding::kMetres32);
    const TestImage labels = scene.labelImage(LabelEncoding::kMono8);
    DepthProjectionOptions options;
    options.max_range = 5.0;
    ProjectionReport r;
    const LabelledCloud skip =
        project(scene, depth, DepthEncoding::kMetres32, labels, LabelEncoding::kMono8, options, &r);
    const size_t beyond = centre > 5.0f ? 2 : 1;
    EXPECT_EQ(r.beyond_max_range, beyond);
    EXPECT_EQ(r.free_rays, 0u);
    EXPECT_EQ(skip.size(), 640u * 480u - beyond);
    EXPECT_FLOAT_EQ(skip.points[0].z(), 1.0f);  // (1, 0): (0, 0) was dropped
    for (uint16_t l : skip.labels) EXPECT_EQ(l, 3);

    options.missing_depth = MissingDepth::kFreeRay;
    const LabelledCloud free =
        project(scene, depth, DepthEncoding::kMetres32, labels, LabelEncoding::kMono8, options, &r);
    EXPECT_EQ(r.beyond_max_range, beyond);
    EXPECT_EQ(r.free_rays, beyond);
    ASSERT_EQ(free.size(), 640u * 480u);
    EXPECT_EQ(free.labels[0], kFreeClassId);
    EXPECT_NEAR(free.points[0].norm(), 5.0, 1e-5);
    expectOnPixelRay(scene.camera, free.points[0], 0, 0);
    const size_t centre_index = 246 * 640 + 310;
    if (centre > 5.0f) {
      EXPECT_EQ(free.labels[centre_index], kFreeClassId);
      EXPECT_NEAR(free.points[centre_index].norm(), 5.0, 1e-5);
    } else {
      EXPECT_EQ(free.labels[centre_index], 3);
      EXPECT_FLOAT_EQ(free.points[centre_index].z(), 4.9f);
    }
  }
}

TEST(DepthProjection, FreeClassPixelWithDepthStaysAtItsDepth) {
  const Scene scene{testCamera(4, 2), [](int, int) { return 3.0f; },
                    [](int u, int v) { return static_cast<uint16_t>(u == 2 && v == 1 ? 0 : 4); }};
  for (MissingDepth mode : {MissingDepth::kSkip, MissingDepth::kFreeRay}) {
    DepthProjectionOptions options;
    options.missing_depth = mode;
    ProjectionReport r;
    const LabelledCloud cloud = project(scene, scene.depthImage(DepthEncoding::kMetres32), DepthEncoding::kMetres32,
                                        scene.labelImage(LabelEncoding::kMono8), LabelEncoding::kMono8, options, &r);
    EXPECT_EQ(r.free_labels, 1u);
    EXPECT_EQ(r.points, 7u);
    EXPECT_EQ(r.free_rays, 0u);
    ASSERT_EQ(cloud.size(), 8u);
    EXPECT_EQ(cloud.labels[6], kFreeClassId);
    EXPECT_FLOAT_EQ(cloud.points[6].z(), 3.0f);
  }
}

TEST(DepthProjection, ColoursLandOnTheirPoints) {
  // Pixel (1, 0) has no depth, so a colour taken from the wrong index shows.
  const Scene scene{testCamera(3, 2), [](int u, int v) { return u == 1 && v == 0 ? 0.0f : 2.0f; },
                    [](int u, int v) { return static_cast<uint16_t>(1 + u + 3 * v); }};
  auto colour = [](int u, int v) {
    return Rgb{static_cast<uint8_t>(50 * u + 1), static_cast<uint8_t>(60 * v + 2), static_cast<uint8_t>(7 + u + v)};
  };
  TestImage rgb(3, 2, 3), bgr(3, 2, 3);
  for (int v = 0; v < 2; ++v)
    for (int u = 0; u < 3; ++u) {
      const Rgb c = colour(u, v);
      rgb.setBytes3(u, v, c.r, c.g, c.b);
      bgr.setBytes3(u, v, c.b, c.g, c.r);
    }
  const TestImage depth = scene.depthImage(DepthEncoding::kMetres32);
  const TestImage labels = scene.labelImage(LabelEncoding::kMono8);
  for (MissingDepth mode : {MissingDepth::kSkip, MissingDepth::kFreeRay}) {
    DepthProjectionOptions options;
    options.missing_depth = mode;
    for (ColourEncoding encoding : {ColourEncoding::kRgb8, ColourEncoding::kBgr8}) {
      const TestImage& image = encoding == ColourEncoding::kRgb8 ? rgb : bgr;
      const LabelledCloud cloud = project(scene, depth, DepthEncoding::kMetres32, labels, LabelEncoding::kMono8,
                                          options, nullptr, &image, encoding);
      ASSERT_EQ(cloud.colours.size(), cloud.size());
      std::vector<Rgb> expected;
      for (int v = 0; v < 2; ++v)
        for (int u = 0; u < 3; ++u)
          if (mode == MissingDepth::kFreeRay || !(u == 1 && v == 0)) expected.push_back(colour(u, v));
      EXPECT_EQ(cloud.colours, expected);
    }
  }
}

TEST(DepthProjection, Mono8AndMono16Labels) {
  const Scene scene{testCamera(16, 16), [](int, int) { return 1.5f; },
                    [](int u, int v) { return static_cast<uint16_t>(16 * v + u); }};  // 0 .. 255
  const TestImage depth = scene.depthImage(DepthEncoding::kMetres32);
  const LabelledCloud mono8 = project(scene, depth, DepthEncoding::kMetres32, scene.labelImage(LabelEncoding::kMono8),
                                      LabelEncoding::kMono8, {}, nullptr);
  const LabelledCloud mono16 = project(scene, depth, DepthEncoding::kMetres32,
                                       scene.labelImage(LabelEncoding::kMono16), LabelEncoding::kMono16, {}, nullptr);
  ASSERT_EQ(mono8.size(), 256u);
  for (size_t i = 0; i < 256; ++i) EXPECT_EQ(mono8.labels[i], i);
  EXPECT_EQ(mono16.labels, mono8.labels);

  // mono16 keeps ids above 255.
  const Scene wide{testCamera(2, 1), [](int, int) { return 1.0f; },
                   [](int u, int) { return static_cast<uint16_t>(u == 0 ? 300 : 65535); }};
  const LabelledCloud cloud = project(wide, wide.depthImage(DepthEncoding::kMetres32), DepthEncoding::kMetres32,
                                      wide.labelImage(LabelEncoding::kMono16), LabelEncoding::kMono16, {}, nullptr);
  EXPECT_EQ(cloud.labels, (std::vector<uint16_t>{300, 65535}));
}

TEST(DepthProjection, RowPaddingIsSkipped) {
  const Scene scene{testCamera(7, 5), [](int u, int v) { return 0.5f + 0.125f * u + 0.25f * v; },
                    [](int u, int v) { return static_cast<uint16_t>(1 + u + 7 * v); }};
  TestImage rgb(7, 5, 3), rgb_padded(7, 5, 3, false, 11);
  for (int v = 0; v < 5; ++v)
    for (int u = 0; u < 7; ++u) {
      rgb.setBytes3(u, v, u, v, 9);
      rgb_padded.setBytes3(u, v, u, v, 9);
    }
  for (DepthEncoding d : {DepthEncoding::kMillimetres16, DepthEncoding::kMetres32})
    for (LabelEncoding l : {LabelEncoding::kMono8, LabelEncoding::kMono16}) {
      const LabelledCloud plain =
          project(scene, scene.depthImage(d), d, scene.labelImage(l), l, {}, nullptr, &rgb);
      const LabelledCloud padded =
          project(scene, scene.depthImage(d, false, 5), d, scene.labelImage(l, false, 3), l, {}, nullptr, &rgb_padded);
      ASSERT_EQ(plain.size(), 35u);
      ASSERT_EQ(padded.size(), 35u);
      for (size_t i = 0; i < 35; ++i) EXPECT_EQ(padded.points[i], plain.points[i]);
      EXPECT_EQ(padded.labels, plain.labels);
      EXPECT_EQ(padded.colours, plain.colours);
      EXPECT_EQ(padded.labels[34], 35);
      EXPECT_FLOAT_EQ(padded.points[34].z(), 0.5f + 0.75f + 1.0f);
    }
}

TEST(DepthProjection, RoundTripOfAFrontoParallelPlane) {
  const Scene scene{testCamera(), [](int, int) { return 3.0f; }, [](int, int) { return uint16_t{5}; }};
  ProjectionReport r;
  const LabelledCloud cloud = project(scene, scene.depthImage(DepthEncoding::kMetres32), DepthEncoding::kMetres32,
                                      scene.labelImage(LabelEncoding::kMono8), LabelEncoding::kMono8, {}, &r);
  ASSERT_EQ(cloud.size(), 640u * 480u);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const octomap::point3d& p = cloud.points[v * 640 + u];
      ASSERT_EQ(p.z(), 3.0f);
      expectOnPixelRay(scene.camera, p, u, v);
    }
}

TEST(DepthProjection, RoundTripOfATiltedPlane) {
  // Plane n . p = c with n = (0.1, -0.2, 1), c = 3: the ray (x, y, 1) meets it at
  // depth c / (n . ray).
  const PinholeCamera camera = testCamera();
  const Scene scene{camera,
                    [&](int u, int v) {
                      const double x = (u - camera.cx) / camera.fx, y = (v - camera.cy) / camera.fy;
                      return static_cast<float>(3.0 / (0.1 * x - 0.2 * y + 1.0));
                    },
                    [](int, int) { return uint16_t{2}; }};
  DepthProjectionOptions options;
  options.decimation = 3;
  const LabelledCloud cloud = project(scene, scene.depthImage(DepthEncoding::kMetres32), DepthEncoding::kMetres32,
                                      scene.labelImage(LabelEncoding::kMono8), LabelEncoding::kMono8, options, nullptr);
  ASSERT_EQ(cloud.size(), 214u * 160u);
  size_t i = 0;
  for (int v = 0; v < 480; v += 3)
    for (int u = 0; u < 640; u += 3, ++i) {
      const octomap::point3d& p = cloud.points[i];
      ASSERT_NEAR(0.1 * p.x() - 0.2 * p.y() + p.z(), 3.0, 1e-5);
      expectOnPixelRay(camera, p, u, v);
    }
}

TEST(DepthProjection, RejectsBadImages) {
  const Scene scene{testCamera(4, 3), [](int, int) { return 1.0f; }, [](int, int) { return uint16_t{1}; }};
  const TestImage depth = scene.depthImage(DepthEncoding::kMillimetres16);
  const TestImage labels = scene.labelImage(LabelEncoding::kMono8);
  const TestImage rgb(4, 3, 3);
  const DepthProjectionOptions options;
  auto call = [&](ImageView d, ImageView l, const ImageView* c, DepthEncoding de = DepthEncoding::kMillimetres16,
                  LabelEncoding le = LabelEncoding::kMono8) {
    return [=] { projectDepthLabels(scene.camera, d, de, l, le, c, ColourEncoding::kRgb8, options); };
  };
  const ImageView c = rgb.view();
  call(depth.view(), labels.view(), &c)();  // the valid call

  ImageView bad = depth.view();
  bad.width = 5;
  expectInvalid(call(bad, labels.view(), nullptr), "depth image is 5x3 but the camera is 4x3");
  bad = labels.view();
  bad.height = 2;
  expectInvalid(call(depth.view(), bad, nullptr), "label image is 4x2");
  bad = rgb.view();
  bad.width = 3;
  expectInvalid(call(depth.view(), labels.view(), &bad), "colour image is 3x3");

  bad = depth.view();
  bad.data = nullptr;
  expectInvalid(call(bad, labels.view(), nullptr), "depth image: data is null");
  bad = rgb.view();
  bad.data = nullptr;
  expectInvalid(call(depth.view(), labels.view(), &bad), "colour image: data is null");

  // 16UC1 needs 8 bytes per row of 4; the 32FC1 reading of the same buffer needs 16.
  expectInvalid(call(depth.view(), labels.view(), nullptr, DepthEncoding::kMetres32), "step 8 is below width 4 x 4");
  expectInvalid(call(depth.view(), labels.view(), nullptr, DepthEncoding::kMillimetres16, LabelEncoding::kMono16),
                "label image: step 4 is below width 4 x 2");
  bad = depth.view();
  bad.size = 23;
  expectInvalid(call(bad, labels.view(), nullptr), "depth image: size 23 is below step 8 x height 3 = 24");
  bad.size = 0;  // a view whose size was never set
  expectInvalid(call(bad, labels.view(), nullptr), "set ImageView::size");
}

TEST(DepthProjection, RejectsBadCameraAndOptions) {
  const Scene scene{testCamera(4, 3), [](int, int) { return 1.0f; }, [](int, int) { return uint16_t{1}; }};
  const TestImage depth = scene.depthImage(DepthEncoding::kMetres32);
  const TestImage labels = scene.labelImage(LabelEncoding::kMono8);
  auto call = [&](const PinholeCamera& camera, const DepthProjectionOptions& options) {
    return [=, &depth, &labels] {
      projectDepthLabels(camera, depth.view(), DepthEncoding::kMetres32, labels.view(), LabelEncoding::kMono8, nullptr,
                         ColourEncoding::kRgb8, options);
    };
  };
  DepthProjectionOptions options;
  options.decimation = 0;
  expectInvalid(call(scene.camera, options), "decimation must be >= 1, got 0");
  for (double range : {0.0, -1.0, double(kNaN), double(kInf)}) {
    options = DepthProjectionOptions();
    options.max_range = range;
    expectInvalid(call(scene.camera, options), "max_range must be finite and positive");
  }

  PinholeCamera camera = scene.camera;
  camera.fx = 0.0;
  expectInvalid(call(camera, {}), "must be positive");
  camera = scene.camera;
  camera.fy = -450.0;
  expectInvalid(call(camera, {}), "must be positive");
  camera = scene.camera;
  camera.cy = kNaN;
  expectInvalid(call(camera, {}), "must be finite");
  camera = scene.camera;
  camera.width = 0;
  expectInvalid([&] { camera.validate(); }, "size 0x3 is not positive");
}

TEST(DepthProjection, CameraFromCameraInfo) {
  const PinholeCamera k = PinholeCamera::fromK(640, 480, {500.0, 0.0, 310.2, 0.0, 450.0, 245.7, 0.0, 0.0, 1.0});
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_EQ(k.fx, 500.0);
  EXPECT_EQ(k.fy, 450.0);
  EXPECT_EQ(k.cx, 310.2);
  EXPECT_EQ(k.cy, 245.7);
  const PinholeCamera p =
      PinholeCamera::fromP(640, 480, {501.0, 0.0, 311.0, -35.0, 0.0, 451.0, 246.0, 0.0, 0.0, 0.0, 1.0, 0.0});
  EXPECT_EQ(p.fx, 501.0);
  EXPECT_EQ(p.fy, 451.0);
  EXPECT_EQ(p.cx, 311.0);
  EXPECT_EQ(p.cy, 246.0);

  expectInvalid([] { PinholeCamera::fromK(640, 480, {}); }, "is the camera calibrated?");
  expectInvalid([] { PinholeCamera::fromK(640, 480, {500.0, 0.5, 310.2, 0.0, 450.0, 245.7, 0.0, 0.0, 1.0}); },
                "is not of the form [fx 0 cx; 0 fy cy; 0 0 1]");
  expectInvalid([] { PinholeCamera::fromK(640, 480, {500.0, 0.0, 310.2, 0.0, 450.0, 245.7, 0.0, 0.0, 2.0}); },
                "K = [");
  expectInvalid(
      [] { PinholeCamera::fromP(640, 480, {500.0, 0.0, 310.2, 0.0, 0.0, 450.0, 245.7, 0.0, 0.0, 0.0, 1.0, 1.0}); },
      "P = [");
  expectInvalid([] { PinholeCamera::fromK(0, 480, {500.0, 0.0, 310.2, 0.0, 450.0, 245.7, 0.0, 0.0, 1.0}); },
                "size 0x480");
}

TEST(DepthProjection, EncodingAndModeNames) {
  EXPECT_EQ(depthEncodingFromString("16UC1"), DepthEncoding::kMillimetres16);
  EXPECT_EQ(depthEncodingFromString("32FC1"), DepthEncoding::kMetres32);
  EXPECT_EQ(labelEncodingFromString("mono8"), LabelEncoding::kMono8);
  EXPECT_EQ(labelEncodingFromString("8UC1"), LabelEncoding::kMono8);
  EXPECT_EQ(labelEncodingFromString("mono16"), LabelEncoding::kMono16);
  EXPECT_EQ(labelEncodingFromString("16UC1"), LabelEncoding::kMono16);
  EXPECT_EQ(colourEncodingFromString("rgb8"), ColourEncoding::kRgb8);
  EXPECT_EQ(colourEncodingFromString("bgr8"), ColourEncoding::kBgr8);
  EXPECT_EQ(missingDepthFromString("skip"), MissingDepth::kSkip);
  EXPECT_EQ(missingDepthFromString("free_ray"), MissingDepth::kFreeRay);

  expectInvalid([] { depthEncodingFromString("mono16"); }, "'16UC1' (mm) or '32FC1' (m), got 'mono16'");
  expectInvalid([] { labelEncodingFromString("32FC1"); }, "'mono8', '8UC1', 'mono16' or '16UC1', got '32FC1'");
  expectInvalid([] { colourEncodingFromString("rgba8"); }, "'rgb8' or 'bgr8', got 'rgba8'");
  expectInvalid([] { missingDepthFromString("free"); }, "'skip' or 'free_ray', got 'free'");
}

}  // namespace
}  // namespace roam
