#include "semantic_octomap/ros/cloud_conversion.h"

#include "semantic_octomap/class_palette.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace roam {
namespace {

using sensor_msgs::PointField;

PointField field(const std::string& name, uint32_t offset, uint8_t datatype) {
  PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = datatype;
  f.count = 1;
  return f;
}

const PointField* findField(const sensor_msgs::PointCloud2& msg, const std::string& name) {
  for (const PointField& f : msg.fields)
    if (f.name == name) return &f;
  return nullptr;
}

size_t sizeOf(uint8_t datatype) {
  switch (datatype) {
    case PointField::INT8:
    case PointField::UINT8: return 1;
    case PointField::INT16:
    case PointField::UINT16: return 2;
    case PointField::INT32:
    case PointField::UINT32:
    case PointField::FLOAT32: return 4;
    case PointField::FLOAT64: return 8;
    default: return 0;
  }
}

template <class T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

/// One field's reader: checks type and bounds once, then reads by offset.
struct FieldReader {
  uint32_t offset;
  uint8_t datatype;

  double real(const uint8_t* point) const {
    return datatype == PointField::FLOAT32 ? load<float>(point + offset) : load<double>(point + offset);
  }
  int64_t integer(const uint8_t* point) const {
    const uint8_t* p = point + offset;
    switch (datatype) {
      case PointField::INT8: return load<int8_t>(p);
      case PointField::UINT8: return load<uint8_t>(p);
      case PointField::INT16: return load<int16_t>(p);
      case PointField::UINT16: return load<uint16_t>(p);
      case PointField::INT32: return load<int32_t>(p);
      default: return load<uint32_t>(p);
    }
  }
};

FieldReader reader(const sensor_msgs::PointCloud2& msg, const std::string& name, bool real) {
  const PointField* f = findField(msg, name);
  if (!f) throw std::invalid_argument("the cloud has no '" + name + "' field");
  const bool is_real = f->datatype == PointField::FLOAT32 || f->datatype == PointField::FLOAT64;
  if (sizeOf(f->datatype) == 0 || (real && !is_real) || (!real && name == "label" && is_real))
    throw std::invalid_argument("field '" + name + "' has datatype " + std::to_string(f->datatype) +
                                (real ? ", expected float32 or float64" : ", expected an integer type"));
  if (f->offset + sizeOf(f->datatype) > msg.point_step)
    throw std::invalid_argument("field '" + name + "' lies beyond point_step " + std::to_string(msg.point_step));
  return {f->offset, f->datatype};
}

}  // namespace

sensor_msgs::PointCloud2 toPointCloud2(const LabelledCloud& cloud, const std_msgs::Header& header) {
  sensor_msgs::PointCloud2 msg;
  msg.header = header;
  msg.height = 1;
  msg.width = static_cast<uint32_t>(cloud.size());
  msg.fields = {field("x", 0, PointField::FLOAT32), field("y", 4, PointField::FLOAT32),
                field("z", 8, PointField::FLOAT32), field("rgb", 12, PointField::FLOAT32),
                field("label", 16, PointField::UINT16)};
  msg.is_bigendian = false;
  msg.point_step = 20;  // 18 bytes of fields, padded to keep floats aligned
  msg.row_step = msg.point_step * msg.width;
  msg.is_dense = true;
  msg.data.assign(static_cast<size_t>(msg.row_step), 0);
  const bool colours = !cloud.colours.empty();
  for (size_t i = 0; i < cloud.size(); ++i) {
    uint8_t* p = &msg.data[i * msg.point_step];
    const float xyz[3] = {cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z()};
    std::memcpy(p, xyz, sizeof(xyz));
    const Rgb c = colours ? cloud.colours[i] : Rgb{255, 255, 255};
    const uint32_t packed = uint32_t(c.r) << 16 | uint32_t(c.g) << 8 | uint32_t(c.b);
    std::memcpy(p + 12, &packed, 4);
    std::memcpy(p + 16, &cloud.labels[i], 2);
  }
  return msg;
}

namespace {

/// The number of points after checking that the layout's sizes agree; throws
/// std::invalid_argument otherwise.
uint64_t checkedPointCount(const sensor_msgs::PointCloud2& msg) {
  if (msg.is_bigendian) throw std::invalid_argument("big-endian clouds are not supported");
  const uint64_t points = static_cast<uint64_t>(msg.width) * msg.height;
  if (msg.point_step == 0 && points > 0) throw std::invalid_argument("point_step is 0");
  if (static_cast<uint64_t>(msg.point_step) * msg.width > msg.row_step)
    throw std::invalid_argument("row_step " + std::to_string(msg.row_step) + " is smaller than width x point_step");
  if (static_cast<uint64_t>(msg.row_step) * msg.height != msg.data.size())
    throw std::invalid_argument("data holds " + std::to_string(msg.data.size()) + " bytes, row_step x height is " +
                                std::to_string(static_cast<uint64_t>(msg.row_step) * msg.height));
  return points;
}

/// Calls visit(first byte of the point) for every point of a checked cloud with points.
template <typename Visit>
void forEachPoint(const sensor_msgs::PointCloud2& msg, Visit visit) {
  for (uint32_t row = 0; row < msg.height; ++row)
    for (uint32_t col = 0; col < msg.width; ++col)
      visit(&msg.data[static_cast<size_t>(row) * msg.row_step + static_cast<size_t>(col) * msg.point_step]);
}

}  // namespace

std::vector<octomap::point3d> surfacePointsFromPointCloud2(const sensor_msgs::PointCloud2& msg) {
  const uint64_t count = checkedPointCount(msg);
  const FieldReader x = reader(msg, "x", true), y = reader(msg, "y", true), z = reader(msg, "z", true);
  const bool labelled = findField(msg, "label") != nullptr;
  const FieldReader label = labelled ? reader(msg, "label", false) : FieldReader{0, 0};
  std::vector<octomap::point3d> points;
  if (count == 0) return points;  // see fromPointCloud2
  points.reserve(count);
  forEachPoint(msg, [&](const uint8_t* p) {
    if (labelled && label.integer(p) == kFreeClassId) return;
    points.emplace_back(static_cast<float>(x.real(p)), static_cast<float>(y.real(p)), static_cast<float>(z.real(p)));
  });
  return points;
}

LabelledCloud fromPointCloud2(const sensor_msgs::PointCloud2& msg) {
  const uint64_t points = checkedPointCount(msg);
  const FieldReader x = reader(msg, "x", true), y = reader(msg, "y", true), z = reader(msg, "z", true);
  const FieldReader label = reader(msg, "label", false);
  const bool has_rgb = findField(msg, "rgb") != nullptr;
  FieldReader rgb{0, 0};
  if (has_rgb) {
    const PointField* f = findField(msg, "rgb");
    if (f->datatype != PointField::FLOAT32 && f->datatype != PointField::UINT32)
      throw std::invalid_argument("field 'rgb' must be float32 or uint32 (packed 0x00RRGGBB)");
    // In 64 bits: an offset near 2^32 would wrap past the check in 32.
    if (uint64_t{f->offset} + 4 > msg.point_step) throw std::invalid_argument("field 'rgb' lies beyond point_step");
    rgb = {f->offset, PointField::UINT32};
  }

  LabelledCloud cloud;
  // Not one pass over the rows of an empty cloud: width 0 with 2^32 - 1 rows passes every
  // check above and took 10 s (the cloud_conversion fuzzer's slow unit).
  if (points == 0) return cloud;
  cloud.points.reserve(points);
  cloud.labels.reserve(points);
  if (has_rgb) cloud.colours.reserve(points);
  forEachPoint(msg, [&](const uint8_t* p) {
    cloud.points.emplace_back(static_cast<float>(x.real(p)), static_cast<float>(y.real(p)),
                              static_cast<float>(z.real(p)));
    const int64_t l = label.integer(p);
    cloud.labels.push_back(static_cast<uint16_t>(l < 0 || l > 65535 ? 65535 : l));
    if (has_rgb) {
      const uint32_t packed = static_cast<uint32_t>(rgb.integer(p));
      cloud.colours.push_back(
          {static_cast<uint8_t>(packed >> 16), static_cast<uint8_t>(packed >> 8), static_cast<uint8_t>(packed)});
    }
  });
  return cloud;
}

}  // namespace roam
