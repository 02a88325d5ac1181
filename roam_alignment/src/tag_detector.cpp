#include "roam_alignment/tag_detector.h"

#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagCircle21h7.h>
#include <apriltag/tagStandard41h12.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace roam {
namespace alignment {

namespace {

struct FamilyFactory {
  const char* name;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};

const FamilyFactory kFamilies[] = {
    {"tag36h11", tag36h11_create, tag36h11_destroy},
    {"tag25h9", tag25h9_create, tag25h9_destroy},
    {"tag16h5", tag16h5_create, tag16h5_destroy},
    {"tagCircle21h7", tagCircle21h7_create, tagCircle21h7_destroy},
    {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
};

const FamilyFactory* findFamily(const std::string& name) {
  for (const FamilyFactory& f : kFamilies)
    if (name == f.name) return &f;
  return nullptr;
}

// Debian's libapriltag exports no matd_destroy(); a matd_t is one malloc'ed block.
void freeMatrix(matd_t* m) { std::free(m); }

}  // namespace

bool PinholeIntrinsics::valid() const {
  return std::isfinite(fx) && fx > 0 && std::isfinite(fy) && fy > 0 && std::isfinite(cx) && std::isfinite(cy);
}

void TagDetectorOptions::validate() const {
  if (!findFamily(family)) {
    std::string known;
    for (const std::string& f : knownTagFamilies()) known += (known.empty() ? "" : ", ") + f;
    throw std::invalid_argument("tag family '" + family + "' unknown; known: " + known);
  }
  // libapriltag builds a decode table growing with C(n, max_hamming); 3 already
  // takes hundreds of MB for tag36h11.
  if (max_hamming < 0 || max_hamming > 2) throw std::invalid_argument("max_hamming must be 0, 1 or 2");
  if (!(quad_decimate >= 1.0)) throw std::invalid_argument("quad_decimate must be at least 1");
  if (threads < 1) throw std::invalid_argument("threads must be at least 1");
}

std::vector<std::string> knownTagFamilies() {
  std::vector<std::string> names;
  for (const FamilyFactory& f : kFamilies) names.emplace_back(f.name);
  return names;
}

struct TagDetector::Impl {
  const FamilyFactory* factory = nullptr;
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;
  ~Impl() {
    if (detector) apriltag_detector_destroy(detector);
    if (family) factory->destroy(family);
  }
};

TagDetector::TagDetector(const TagDetectorOptions& options) : options_(options), impl_(std::make_unique<Impl>()) {
  options_.validate();
  impl_->factory = findFamily(options_.family);
  impl_->family = impl_->factory->create();
  impl_->detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(impl_->detector, impl_->family, options_.max_hamming);
  impl_->detector->quad_decimate = static_cast<float>(options_.quad_decimate);
  impl_->detector->nthreads = options_.threads;
}

TagDetector::~TagDetector() = default;

std::vector<TagDetection> TagDetector::detect(const GreyImage& image, const PinholeIntrinsics& intrinsics,
                                              double tag_size) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height))
    throw std::invalid_argument("grey image: pixels do not match its size");
  if (!intrinsics.valid()) throw std::invalid_argument("camera intrinsics: focal lengths must be positive");
  if (!std::isfinite(tag_size) || tag_size <= 0) throw std::invalid_argument("tag size must be positive");

  // A tag spans total_width cells of at least a pixel each in the image the quads are
  // searched in; a smaller image holds none, and libapriltag 3.3 crashes on images
  // under 3 pixels across or high after decimation.
  const double min_size = impl_->family->total_width * options_.quad_decimate;
  if (image.width < min_size || image.height < min_size) return {};

  // libapriltag only reads the buffer; its image type has no const.
  image_u8_t wrapped{image.width, image.height, image.width, const_cast<uint8_t*>(image.pixels.data())};
  zarray_t* found = apriltag_detector_detect(impl_->detector, &wrapped);
  std::vector<TagDetection> out;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    // libapriltag's corners put pixel i's centre at i + 0.5, CameraInfo at i: the
    // principal point moves by half a pixel between the two (as in roam_sim's
    // test_tag_detection, which this pose matches on rendered images).
    apriltag_detection_info_t info{det, tag_size, intrinsics.fx, intrinsics.fy, intrinsics.cx + 0.5,
                                   intrinsics.cy + 0.5};
    apriltag_pose_t pose;
    TagDetection d;
    d.id = det->id;
    d.hamming = det->hamming;
    d.decision_margin = det->decision_margin;
    d.pose_error = estimate_tag_pose(&info, &pose);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) d.camera_T_tag.linear()(r, c) = MATD_EL(pose.R, r, c);
      d.camera_T_tag.translation()[r] = MATD_EL(pose.t, r, 0);
    }
    freeMatrix(pose.R);
    freeMatrix(pose.t);
    out.push_back(d);
  }
  apriltag_detections_destroy(found);
  return out;
}

}  // namespace alignment
}  // namespace roam
