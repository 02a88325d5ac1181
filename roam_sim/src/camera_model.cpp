#include "roam_sim/camera_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace roam {
namespace sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

void validate(int width, int height, double fx, double fy, double cx, double cy, double rate_hz, double max_range) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("CameraModel: width and height must be positive, got " + std::to_string(width) +
                                " x " + std::to_string(height));
  if (!std::isfinite(fx) || !std::isfinite(fy) || fx <= 0 || fy <= 0)
    throw std::invalid_argument("CameraModel: fx and fy must be finite and positive");
  if (!std::isfinite(cx) || !std::isfinite(cy))
    throw std::invalid_argument("CameraModel: cx and cy must be finite");
  if (!std::isfinite(rate_hz) || rate_hz <= 0) throw std::invalid_argument("CameraModel: rate must be positive");
  if (!std::isfinite(max_range) || max_range <= 0)
    throw std::invalid_argument("CameraModel: max range must be finite and positive");
}

}  // namespace

CameraModel::CameraModel() : CameraModel(fromHorizontalFov(160, 120, 87.0 * kPi / 180.0)) {}

CameraModel::CameraModel(int width, int height, double fx, double fy, double cx, double cy, double rate_hz,
                         double max_range)
    : width_(width), height_(height), fx_(fx), fy_(fy), cx_(cx), cy_(cy), rate_hz_(rate_hz), max_range_(max_range) {
  validate(width, height, fx, fy, cx, cy, rate_hz, max_range);
}

CameraModel CameraModel::fromHorizontalFov(int width, int height, double horizontal_fov, double rate_hz,
                                           double max_range) {
  if (!(horizontal_fov > 0 && horizontal_fov < kPi))
    throw std::invalid_argument("CameraModel: horizontal field of view must be in (0, pi) rad");
  // The field of view spans the outer edges of the outer pixels, width pixels in all;
  // the centre (width - 1) / 2 makes the image symmetric for centre-of-pixel rays.
  const double f = 0.5 * width / std::tan(0.5 * horizontal_fov);
  return CameraModel(width, height, f, f, 0.5 * (width - 1), 0.5 * (height - 1), rate_hz, max_range);
}

CameraModel CameraModel::fromIntrinsics(int width, int height, double fx, double fy, double cx, double cy,
                                        double rate_hz, double max_range) {
  return CameraModel(width, height, fx, fy, cx, cy, rate_hz, max_range);
}

double CameraModel::horizontalFov() const {
  return std::atan((cx_ + 0.5) / fx_) + std::atan((width_ - 0.5 - cx_) / fx_);
}

Eigen::Matrix3d CameraModel::K() const {
  Eigen::Matrix3d K;
  K << fx_, 0, cx_, 0, fy_, cy_, 0, 0, 1;
  return K;
}

Eigen::Isometry3d cameraBodyToOptical() {
  Eigen::Matrix3d body_R_optical;
  // Columns: the optical x (right), y (down), z (forward) axes in body coordinates.
  body_R_optical << 0, 0, 1,
                    -1, 0, 0,
                    0, -1, 0;
  Eigen::Isometry3d body_T_optical = Eigen::Isometry3d::Identity();
  body_T_optical.linear() = body_R_optical;
  return body_T_optical;
}

}  // namespace sim
}  // namespace roam
