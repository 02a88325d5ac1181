#include "roam_alignment/pose_average.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roam {
namespace alignment {

namespace {

// log and exp of SO(3) as rotation vectors; Eigen's AngleAxis handles small angles.
Eigen::Vector3d logSo3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d expSo3(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

constexpr int kMaxIterations = 20;
constexpr double kConvergedStep = 1e-12;  // [rad]

}  // namespace

Eigen::Isometry3d meanPose(const std::vector<Eigen::Isometry3d>& poses) {
  if (poses.empty()) throw std::invalid_argument("meanPose: no poses");
  Eigen::Matrix3d R = poses.front().linear();
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    for (const Eigen::Isometry3d& p : poses) step += logSo3(R.transpose() * p.linear());
    step /= static_cast<double>(poses.size());
    R = R * expSo3(step);
    if (step.norm() < kConvergedStep) break;
  }
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (const Eigen::Isometry3d& p : poses) t += p.translation();
  Eigen::Isometry3d mean = Eigen::Isometry3d::Identity();
  // Re-orthonormalise: twenty products of rotations drift by a few ulps.
  mean.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  mean.translation() = t / static_cast<double>(poses.size());
  return mean;
}

PoseSpread spreadAbout(const std::vector<Eigen::Isometry3d>& poses, const Eigen::Isometry3d& mean) {
  PoseSpread s;
  for (const Eigen::Isometry3d& p : poses) {
    s.position = std::max(s.position, (p.translation() - mean.translation()).norm());
    s.angle = std::max(s.angle, Eigen::AngleAxisd(mean.linear().transpose() * p.linear()).angle());
  }
  return s;
}

void PoseAveragerOptions::validate() const {
  if (num_samples < 1) throw std::invalid_argument("num_samples must be at least 1");
  if (!(max_position_deviation > 0) || !std::isfinite(max_position_deviation))
    throw std::invalid_argument("max_position_deviation must be positive");
  if (!(max_angle_deviation > 0) || !(max_angle_deviation < M_PI))
    throw std::invalid_argument("max_angle_deviation must be in (0, pi)");
}

PoseAverager::PoseAverager(const PoseAveragerOptions& options) : options_(options) { options_.validate(); }

void PoseAverager::add(const Eigen::Isometry3d& pose) {
  window_.push_back(pose);
  while (window_.size() > static_cast<size_t>(options_.num_samples)) window_.pop_front();
}

PoseSpread PoseAverager::spread() const {
  if (window_.empty()) return {};
  const std::vector<Eigen::Isometry3d> poses(window_.begin(), window_.end());
  return spreadAbout(poses, meanPose(poses));
}

std::optional<Eigen::Isometry3d> PoseAverager::estimate() const {
  if (!full()) return std::nullopt;
  const std::vector<Eigen::Isometry3d> poses(window_.begin(), window_.end());
  const Eigen::Isometry3d mean = meanPose(poses);
  const PoseSpread s = spreadAbout(poses, mean);
  if (s.position > options_.max_position_deviation || s.angle > options_.max_angle_deviation) return std::nullopt;
  return mean;
}

}  // namespace alignment
}  // namespace roam
