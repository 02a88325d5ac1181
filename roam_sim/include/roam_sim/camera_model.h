#ifndef ROAM_SIM_CAMERA_MODEL_H
#define ROAM_SIM_CAMERA_MODEL_H

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace roam {
namespace sim {

/// Pinhole model of the simulated camera: a rectified image (no distortion, no skew),
/// the frame rate it runs at and the range beyond which the depth sensor sees nothing.
///
/// Pixel (u, v) is the integer column and row; its centre looks along
/// ((u - cx) / fx, (v - cy) / fy, 1) in the optical frame (x right, y down, z forward,
/// REP 103/118), which is the convention of sensor_msgs/CameraInfo, OpenCV and the
/// mapping's depth projection, so a rendered image back-projects exactly.
/// A camera's pose is world_T_camera, with "camera" always this optical frame.
class CameraModel {
 public:
  /// 160 x 120 pixels, 87 deg horizontal field of view (a RealSense D455 depth camera,
  /// as on the dissertation's Jackals, Sec. 6.6), 10 Hz, 10 m.
  CameraModel();

  /// Square pixels, principal point at the image centre. Throws std::invalid_argument
  /// as validate() does, or for a field of view outside (0, pi).
  static CameraModel fromHorizontalFov(int width, int height, double horizontal_fov, double rate_hz = 10.0,
                                       double max_range = 10.0);
  /// Explicit intrinsics (e.g. taken from a real camera's CameraInfo K).
  /// Throws std::invalid_argument as validate() does.
  static CameraModel fromIntrinsics(int width, int height, double fx, double fy, double cx, double cy,
                                    double rate_hz = 10.0, double max_range = 10.0);

  int width() const { return width_; }
  int height() const { return height_; }
  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  double rateHz() const { return rate_hz_; }
  double maxRange() const { return max_range_; }  ///< [m] along the pixel ray
  double horizontalFov() const;                   ///< [rad], edge to edge of the image

  /// Unit direction of the ray through image point (u, v), optical frame; integer
  /// (u, v) is the centre of that pixel, fractions reach across it.
  Eigen::Vector3d ray(double u, double v) const {
    return Eigen::Vector3d((u - cx_) / fx_, (v - cy_) / fy_, 1.0).normalized();
  }

  /// Row-major 3x3 K of CameraInfo.
  Eigen::Matrix3d K() const;

 private:
  CameraModel(int width, int height, double fx, double fy, double cx, double cy, double rate_hz, double max_range);

  int width_, height_;
  double fx_, fy_, cx_, cy_;
  double rate_hz_, max_range_;
};

/// body_T_optical: the optical frame (x right, y down, z forward) seen from a camera
/// body frame that follows REP 103 (x forward, y left, z up), so a camera mounted on a
/// robot is world_T_base * base_T_camera_body * cameraBodyToOptical().
Eigen::Isometry3d cameraBodyToOptical();

}  // namespace sim
}  // namespace roam

#endif
