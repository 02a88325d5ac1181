#include "semantic_octomap/ros/heap_trimmer.h"

#include <malloc.h>

namespace roam {

HeapTrimmer::HeapTrimmer(ros::NodeHandle nh, double period_s) {
  // A fixed threshold also switches glibc's dynamic adjustment off.
  mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
  mallopt(M_ARENA_MAX, kMaxArenas);
  timer_ = nh.createWallTimer(ros::WallDuration(period_s), [](const ros::WallTimerEvent&) { trimNow(); });
}

void HeapTrimmer::trimNow() { malloc_trim(0); }

}  // namespace roam
