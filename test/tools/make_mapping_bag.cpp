// make_mapping_bag: renders the office room of tools/synthetic_scene.h from a short
// camera trajectory and writes the bag the mapping rostest plays (test/bags/mapping_room.bag).
//
//   make_mapping_bag [output.bag]      (default: test/bags/mapping_room.bag of this checkout)
//
// 24 frames at 10 Hz, 160x120 pixels, fx = fy = 120: robot1 turns once on the spot
// (15 degrees per frame, so every surface is seen in several frames) while creeping
// forward 2.5 cm per frame. Topics (all stamps of a frame equal):
//   /tf                                tf2_msgs/TFMessage: world -> robot1/odom (fixed
//                                      offset), robot1/odom -> robot1/base_link (the
//                                      motion), robot1/base_link -> robot1/camera (mount)
//   /robot1/camera/depth/camera_info   sensor_msgs/CameraInfo (K, P; plumb_bob, D = 0)
//   /robot1/camera/depth/image         32FC1 z-depth [m], 0 = no return
//   /robot1/camera/labels/image        mono16 class ids of config/classes_office.yaml
//   /robot1/camera/rgb/image           rgb8 shaded class colours
// Range noise 1 cm (along the ray), 2% of labels replaced by another class, fixed seed:
// the same bag on every run.
#include <geometry_msgs/TransformStamped.h>
#include <rosbag/bag.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <random>
#include <string>

#include "tools/synthetic_scene.h"

namespace {

namespace synthetic = roam::synthetic;
namespace office = roam::synthetic::office;

constexpr int kFrames = 24;
constexpr double kRate = 10.0;  // [Hz]
const ros::Time kStart(1700000000, 0);
const synthetic::Intrinsics kCamera{160, 120, 120.0, 120.0, 79.5, 59.5};
constexpr double kCameraHeight = 1.0, kCameraAhead = 0.15;  // mount on base_link [m]
constexpr double kCameraPitch = 15.0 * M_PI / 180.0;        // tilted down
constexpr double kStep = 0.025;                            // [m] forward per frame
constexpr unsigned kSeed = 4242;

const std::string kWorld = "world", kOdom = "robot1/odom", kBase = "robot1/base_link", kCameraFrame = "robot1/camera";

tf2::Transform worldToOdom() {
  tf2::Quaternion q;
  q.setRPY(0, 0, 0.05);
  return tf2::Transform(q, tf2::Vector3(0.3, -0.2, 0.0));
}

/// The optical frame (x right, y down, z forward) on base_link, looking along base x
/// tilted down by kCameraPitch; its columns are the optical axes in base_link.
tf2::Transform baseToCamera() {
  const double c = std::cos(kCameraPitch), s = std::sin(kCameraPitch);
  const tf2::Matrix3x3 R(0, -s, c,   //
                         -1, 0, 0,   //
                         0, -c, -s);
  return tf2::Transform(R, tf2::Vector3(kCameraAhead, 0.0, kCameraHeight));
}

/// Frame i: heading i * 15 degrees, after i steps of kStep along the earlier headings.
tf2::Transform odomToBase(int i) {
  double x = 0, y = 0;
  for (int k = 0; k < i; ++k) {
    x += kStep * std::cos(k * 2 * M_PI / kFrames);
    y += kStep * std::sin(k * 2 * M_PI / kFrames);
  }
  tf2::Quaternion q;
  q.setRPY(0, 0, i * 2 * M_PI / kFrames);
  return tf2::Transform(q, tf2::Vector3(x, y, 0));
}

geometry_msgs::TransformStamped toMsg(const tf2::Transform& t, const std::string& parent, const std::string& child,
                                      const ros::Time& stamp) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform.translation.x = t.getOrigin().x();
  m.transform.translation.y = t.getOrigin().y();
  m.transform.translation.z = t.getOrigin().z();
  const tf2::Quaternion q = t.getRotation();
  m.transform.rotation.x = q.x();
  m.transform.rotation.y = q.y();
  m.transform.rotation.z = q.z();
  m.transform.rotation.w = q.w();
  return m;
}

synthetic::CameraPose cameraPose(const tf2::Transform& world_T_camera) {
  const tf2::Matrix3x3& R = world_T_camera.getBasis();
  const tf2::Vector3& t = world_T_camera.getOrigin();
  std::array<double, 9> rows{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rows[3 * r + c] = R[r][c];
  return synthetic::CameraPose::fromRotation(octomap::point3d(t.x(), t.y(), t.z()), rows);
}

sensor_msgs::CameraInfo cameraInfo(const ros::Time& stamp) {
  sensor_msgs::CameraInfo info;
  info.header.stamp = stamp;
  info.header.frame_id = kCameraFrame;
  info.width = kCamera.width;
  info.height = kCamera.height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {kCamera.fx, 0, kCamera.cx, 0, kCamera.fy, kCamera.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {kCamera.fx, 0, kCamera.cx, 0, 0, kCamera.fy, kCamera.cy, 0, 0, 0, 1, 0};
  return info;
}

template <class T>
sensor_msgs::Image image(const ros::Time& stamp, const std::string& encoding, int channels, const T* pixels) {
  sensor_msgs::Image msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = kCameraFrame;
  msg.width = kCamera.width;
  msg.height = kCamera.height;
  msg.encoding = encoding;
  msg.is_bigendian = 0;  // written from this (little-endian) machine's memory
  msg.step = static_cast<uint32_t>(kCamera.width * channels * sizeof(T));
  msg.data.resize(static_cast<size_t>(msg.step) * msg.height);
  std::memcpy(msg.data.data(), pixels, msg.data.size());
  return msg;
}

std::string defaultOutput() {
#ifdef ROAM_REPOSITORY_DIR
  return std::string(ROAM_REPOSITORY_DIR) + "/test/bags/mapping_room.bag";
#else
  return "mapping_room.bag";
#endif
}

int run(const std::string& path) {
  const synthetic::Scene scene = office::makeScene();
  const roam::ClassPalette palette = office::palette();
  synthetic::RenderOptions options;
  options.max_range = 10.0;
  options.noise.range_sigma = 0.01;
  options.noise.mislabel_rate = 0.02;
  options.noise.classes = office::classIds();
  options.colours = palette.classes();
  std::mt19937 rng(kSeed);

  std::filesystem::create_directories(std::filesystem::path(path).parent_path().empty()
                                          ? std::filesystem::path(".")
                                          : std::filesystem::path(path).parent_path());
  const std::string temporary = path + ".tmp";
  {
    rosbag::Bag bag(temporary, rosbag::bagmode::Write);
    bag.setCompression(rosbag::compression::BZ2);
    std::printf("frame  stamp              camera in world (x, y, z)  heading  returns  hit classes\n");
    for (int i = 0; i < kFrames; ++i) {
      const ros::Time stamp = kStart + ros::Duration(i / kRate);
      const tf2::Transform odom_T_base = odomToBase(i);
      tf2_msgs::TFMessage tf;
      tf.transforms = {toMsg(worldToOdom(), kWorld, kOdom, stamp), toMsg(odom_T_base, kOdom, kBase, stamp),
                       toMsg(baseToCamera(), kBase, kCameraFrame, stamp)};
      const tf2::Transform world_T_camera = worldToOdom() * odom_T_base * baseToCamera();
      const synthetic::Rendering r = synthetic::render(scene, kCamera, cameraPose(world_T_camera), options, rng);

      bag.write("/tf", stamp, tf);
      bag.write("/robot1/camera/depth/camera_info", stamp, cameraInfo(stamp));
      bag.write("/robot1/camera/depth/image", stamp, image(stamp, "32FC1", 1, r.depth.data()));
      bag.write("/robot1/camera/labels/image", stamp, image(stamp, "mono16", 1, r.labels.data()));
      bag.write("/robot1/camera/rgb/image", stamp, image(stamp, "rgb8", 3, r.rgb.data()));

      size_t returns = 0, per_class[8] = {};
      for (size_t p = 0; p < r.true_labels.size(); ++p)
        if (r.true_labels[p]) {
          ++returns;
          if (r.true_labels[p] < 8) ++per_class[r.true_labels[p]];
        }
      std::string classes;
      for (const roam::SemanticClass& c : palette.classes())
        if (per_class[c.id]) classes += " " + c.name + ":" + std::to_string(per_class[c.id]);
      const tf2::Vector3 o = world_T_camera.getOrigin();
      std::printf("%5d  %.3f  (%5.2f, %5.2f, %4.2f)        %5.0f deg  %7zu %s\n", i, stamp.toSec(), o.x(), o.y(), o.z(),
                  i * 360.0 / kFrames, returns, classes.c_str());
    }
    bag.close();
  }
  std::filesystem::rename(temporary, path);
  std::printf("wrote %s: %d frames at %.0f Hz, %dx%d (fx %.0f, fy %.0f), %ju bytes (bz2)\n", path.c_str(), kFrames,
              kRate, kCamera.width, kCamera.height, kCamera.fx, kCamera.fy,
              static_cast<uintmax_t>(std::filesystem::file_size(path)));
  std::printf("topics: /tf (%s -> %s -> %s -> %s), /robot1/camera/depth/{image (32FC1 m), camera_info}, "
              "/robot1/camera/labels/image (mono16), /robot1/camera/rgb/image (rgb8)\n",
              kWorld.c_str(), kOdom.c_str(), kBase.c_str(), kCameraFrame.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))) {
    std::fprintf(argc > 2 ? stderr : stdout, "usage: make_mapping_bag [output.bag]   (default %s)\n",
                 defaultOutput().c_str());
    return argc > 2 ? 1 : 0;
  }
  try {
    return run(argc == 2 ? argv[1] : defaultOutput());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_mapping_bag: error: %s\n", e.what());
    return 1;
  }
}
