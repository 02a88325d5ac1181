#include "semantic_octomap/depth_projection.h"

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <vector>

namespace roam {
namespace {

// Pixels are assembled byte by byte in the image's byte order, so neither the host's
// byte order nor the alignment of data + offset matters.
inline uint16_t read16(const uint8_t* p, bool big_endian) {
  return big_endian ? static_cast<uint16_t>(p[0] << 8 | p[1]) : static_cast<uint16_t>(p[0] | p[1] << 8);
}

inline float readFloat32(const uint8_t* p, bool big_endian) {
  const uint32_t b0 = p[0], b1 = p[1], b2 = p[2], b3 = p[3];
  const uint32_t bits = big_endian ? (b0 << 24 | b1 << 16 | b2 << 8 | b3) : (b3 << 24 | b2 << 16 | b1 << 8 | b0);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

size_t bytesPerPixel(DepthEncoding e) { return e == DepthEncoding::kMillimetres16 ? 2 : 4; }
size_t bytesPerPixel(LabelEncoding e) { return e == LabelEncoding::kMono8 ? 1 : 2; }

void checkImage(const char* name, const ImageView& image, size_t bytes_per_pixel, const PinholeCamera& camera) {
  const std::string what = std::string("projectDepthLabels: ") + name + " image";
  if (image.data == nullptr) throw std::invalid_argument(what + ": data is null");
  if (image.width != camera.width || image.height != camera.height)
    throw std::invalid_argument(what + " is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " but the camera is " + std::to_string(camera.width) + "x" +
                                std::to_string(camera.height));
  const size_t row_bytes = static_cast<size_t>(image.width) * bytes_per_pixel;
  if (image.step < row_bytes)
    throw std::invalid_argument(what + ": step " + std::to_string(image.step) + " is below width " +
                                std::to_string(image.width) + " x " + std::to_string(bytes_per_pixel) +
                                " bytes per pixel = " + std::to_string(row_bytes));
  const size_t needed = image.step * static_cast<size_t>(image.height);
  if (image.size < needed)
    throw std::invalid_argument(what + ": size " + std::to_string(image.size) + " is below step " +
                                std::to_string(image.step) + " x height " + std::to_string(image.height) + " = " +
                                std::to_string(needed) + " bytes (set ImageView::size to Image::data.size())");
}

// Intrinsics with skew or a scaled last row would need a different back-projection;
// rejecting them beats silently using only fx, fy, cx and cy.
template <size_t N>
void checkPinholeForm(const char* name, const std::array<double, N>& m, std::initializer_list<size_t> zeros,
                      size_t one) {
  bool ok = m[one] == 1.0;
  for (size_t i : zeros) ok = ok && m[i] == 0.0;
  if (ok) return;
  std::string values;
  for (double x : m) values += (values.empty() ? "" : ", ") + std::to_string(x);
  throw std::invalid_argument(std::string("PinholeCamera: ") + name + " = [" + values + "] is not of the form " +
                              (N == 9 ? "[fx 0 cx; 0 fy cy; 0 0 1]" : "[fx 0 cx Tx; 0 fy cy Ty; 0 0 1 0]") +
                              " (skew or a scaled last row are not supported)");
}

}  // namespace

PinholeCamera PinholeCamera::fromK(int width, int height, const std::array<double, 9>& K) {
  PinholeCamera camera{width, height, K[0], K[4], K[2], K[5]};
  camera.validate();  // first: an uncalibrated CameraInfo (all zero) is reported as such
  checkPinholeForm("K", K, {1, 3, 6, 7}, 8);
  return camera;
}

PinholeCamera PinholeCamera::fromP(int width, int height, const std::array<double, 12>& P) {
  PinholeCamera camera{width, height, P[0], P[5], P[2], P[6]};
  camera.validate();
  checkPinholeForm("P", P, {1, 4, 8, 9, 11}, 10);
  return camera;
}

void PinholeCamera::validate() const {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("PinholeCamera: size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is not positive");
  if (!std::isfinite(fx) || !std::isfinite(fy) || !std::isfinite(cx) || !std::isfinite(cy))
    throw std::invalid_argument("PinholeCamera: fx, fy, cx and cy must be finite");
  // An uncalibrated CameraInfo has K all zero; it lands here.
  if (!(fx > 0.0 && fy > 0.0))
    throw std::invalid_argument("PinholeCamera: focal lengths fx = " + std::to_string(fx) +
                                ", fy = " + std::to_string(fy) + " must be positive (is the camera calibrated?)");
}

MissingDepth missingDepthFromString(const std::string& name) {
  if (name == "skip") return MissingDepth::kSkip;
  if (name == "free_ray") return MissingDepth::kFreeRay;
  throw std::invalid_argument("missing depth mode must be 'skip' or 'free_ray', got '" + name + "'");
}

void DepthProjectionOptions::validate() const {
  if (decimation < 1)
    throw std::invalid_argument("DepthProjectionOptions: decimation must be >= 1, got " + std::to_string(decimation));
  // Finite because kFreeRay puts points at max_range.
  if (!(max_range > 0.0 && std::isfinite(max_range)))
    throw std::invalid_argument("DepthProjectionOptions: max_range must be finite and positive, got " +
                                std::to_string(max_range));
}

DepthEncoding depthEncodingFromString(const std::string& encoding) {
  if (encoding == "16UC1") return DepthEncoding::kMillimetres16;
  if (encoding == "32FC1") return DepthEncoding::kMetres32;
  throw std::invalid_argument("depth image encoding must be '16UC1' (mm) or '32FC1' (m), got '" + encoding + "'");
}

LabelEncoding labelEncodingFromString(const std::string& encoding) {
  if (encoding == "mono8" || encoding == "8UC1") return LabelEncoding::kMono8;
  if (encoding == "mono16" || encoding == "16UC1") return LabelEncoding::kMono16;
  throw std::invalid_argument("label image encoding must be 'mono8', '8UC1', 'mono16' or '16UC1', got '" +
                              encoding + "'");
}

ColourEncoding colourEncodingFromString(const std::string& encoding) {
  if (encoding == "rgb8") return ColourEncoding::kRgb8;
  if (encoding == "bgr8") return ColourEncoding::kBgr8;
  throw std::invalid_argument("colour image encoding must be 'rgb8' or 'bgr8', got '" + encoding + "'");
}

LabelledCloud projectDepthLabels(const PinholeCamera& camera, const ImageView& depth, DepthEncoding depth_encoding,
                                 const ImageView& labels, LabelEncoding label_encoding, const ImageView* rgb,
                                 ColourEncoding colour_encoding, const DepthProjectionOptions& options,
                                 ProjectionReport* report) {
  camera.validate();
  options.validate();
  checkImage("depth", depth, bytesPerPixel(depth_encoding), camera);
  checkImage("label", labels, bytesPerPixel(label_encoding), camera);
  if (rgb) checkImage("colour", *rgb, 3, camera);

  const size_t n = static_cast<size_t>(options.decimation);
  const size_t cols = (static_cast<size_t>(camera.width) + n - 1) / n;
  const size_t rows = (static_cast<size_t>(camera.height) + n - 1) / n;

  // The ray through pixel (u, v) is (x, y, 1) with x = (u - cx) / fx, y = (v - cy) / fy:
  // x depends on the column only and y on the row only.
  std::vector<float> ray_x(cols), ray_x2(cols);
  for (size_t i = 0; i < cols; ++i) {
    ray_x[i] = static_cast<float>((static_cast<double>(i * n) - camera.cx) / camera.fx);
    ray_x2[i] = ray_x[i] * ray_x[i];
  }

  // One row is decoded into these first, so the projection loop is encoding-free.
  std::vector<float> row_depth(cols);
  std::vector<uint16_t> row_label(cols);
  std::vector<Rgb> row_colour(rgb ? cols : 0);

  ProjectionReport r;
  r.pixels_used = cols * rows;
  LabelledCloud cloud;
  cloud.points.reserve(r.pixels_used);
  cloud.labels.reserve(r.pixels_used);
  if (rgb) cloud.colours.reserve(r.pixels_used);

  const bool free_rays = options.missing_depth == MissingDepth::kFreeRay;
  const float max_range = static_cast<float>(options.max_range);
  const float max_range2 = max_range * max_range;
  const float inf = std::numeric_limits<float>::infinity();
  const size_t red = colour_encoding == ColourEncoding::kRgb8 ? 0 : 2;

  for (size_t j = 0; j < rows; ++j) {
    const size_t v = j * n;
    const uint8_t* d_row = depth.data + v * depth.step;
    if (depth_encoding == DepthEncoding::kMillimetres16) {
      // Division, not * 0.001f, so that k mm gives the float nearest to k / 1000 m,
      // exactly what a 32FC1 image of the same scene holds.
      for (size_t i = 0; i < cols; ++i) row_depth[i] = read16(d_row + 2 * i * n, depth.big_endian) / 1000.0f;
    } else {
      for (size_t i = 0; i < cols; ++i) row_depth[i] = readFloat32(d_row + 4 * i * n, depth.big_endian);
    }
    const uint8_t* l_row = labels.data + v * labels.step;
    if (label_encoding == LabelEncoding::kMono8) {
      for (size_t i = 0; i < cols; ++i) row_label[i] = l_row[i * n];
    } else {
      for (size_t i = 0; i < cols; ++i) row_label[i] = read16(l_row + 2 * i * n, labels.big_endian);
    }
    if (rgb) {
      const uint8_t* c_row = rgb->data + v * rgb->step;
      for (size_t i = 0; i < cols; ++i) {
        const uint8_t* c = c_row + 3 * i * n;
        row_colour[i] = Rgb{c[red], c[1], c[2 - red]};
      }
    }

    const float ray_y = static_cast<float>((static_cast<double>(v) - camera.cy) / camera.fy);
    const float ray_yz2 = ray_y * ray_y + 1.0f;
    for (size_t i = 0; i < cols; ++i) {
      const auto emit = [&](float z, uint16_t label) {
        cloud.points.emplace_back(ray_x[i] * z, ray_y * z, z);
        cloud.labels.push_back(label);
        if (rgb) cloud.colours.push_back(row_colour[i]);
      };
      const float d = row_depth[i];
      const float ray_norm2 = ray_x2[i] + ray_yz2;  // |(x, y, 1)|^2, so range = d * |ray|
      if (!(d > 0.0f && d < inf)) {  // also catches NaN
        ++r.missing_depth;
      } else if (d * d * ray_norm2 > max_range2) {
        ++r.beyond_max_range;
      } else {
        const uint16_t label = row_label[i];
        ++(label == kFreeClassId ? r.free_labels : r.points);
        emit(d, label);
        continue;
      }
      if (!free_rays) continue;
      // The depth at which the pixel ray reaches max_range.
      emit(max_range / std::sqrt(ray_norm2), kFreeClassId);
      ++r.free_rays;
    }
  }
  if (report) *report = r;
  return cloud;
}

}  // namespace roam
