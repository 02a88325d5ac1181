#include "roam_alignment/tag_aligner.h"

#include <cmath>
#include <stdexcept>

#include "roam_alignment/world_alignment.h"

namespace roam {
namespace alignment {

void TagAlignerOptions::validate() const {
  detector.validate();
  averaging.validate();
  if (tag_id < 0) throw std::invalid_argument("tag_id must not be negative");
  if (!std::isfinite(tag_size) || tag_size <= 0) throw std::invalid_argument("tag_size must be positive");
  if (!world_T_tag.matrix().allFinite()) throw std::invalid_argument("world_T_tag must be finite");
}

// The options are validated before any member is built from them.
TagAligner::TagAligner(const TagAlignerOptions& options)
    : options_((options.validate(), options)), detector_(options.detector), averager_(options.averaging) {}

AlignmentStep TagAligner::find(const GreyImage& image, const PinholeIntrinsics& intrinsics) {
  AlignmentStep step;
  step.samples = averager_.size();
  for (const TagDetection& d : detector_.detect(image, intrinsics, options_.tag_size)) {
    if (d.id != options_.tag_id) {
      step.other_ids.push_back(d.id);
      continue;
    }
    ++step.copies;
    step.detection = d;
  }
  // Two sightings of the world tag in one image are two printed copies: neither can be
  // trusted to be the one the team's world is defined by, so neither is used.
  if (step.copies > 1) step.detection.reset();
  step.outcome = step.detection ? AlignmentStep::kCollecting : AlignmentStep::kNoTag;
  return step;
}

void TagAligner::add(AlignmentStep& step, const Eigen::Isometry3d& odom_T_camera) {
  if (!step.detection) throw std::invalid_argument("TagAligner::add: the step holds no sighting of the tag");
  averager_.add(alignment::worldTOdom(options_.world_T_tag, step.detection->camera_T_tag, odom_T_camera));
  step.samples = averager_.size();
  step.spread = averager_.spread();
  const std::optional<Eigen::Isometry3d> estimate = averager_.estimate();
  if (estimate) {
    world_T_odom_ = estimate;
    step.outcome = AlignmentStep::kAligned;
  } else {
    step.outcome = averager_.full() ? AlignmentStep::kInconsistent : AlignmentStep::kCollecting;
  }
}

void TagAligner::reset() {
  averager_.clear();
  world_T_odom_.reset();
}

}  // namespace alignment
}  // namespace roam
