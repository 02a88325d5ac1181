#ifndef SEMANTIC_OCTOMAP_ROS_HEAP_TRIMMER_H
#define SEMANTIC_OCTOMAP_ROS_HEAP_TRIMMER_H

#include <ros/ros.h>

namespace roam {

/// Keeps a long-running nodelet manager's resident memory at its live heap (glibc).
///
/// The big buffers of a robot's nodelets (map messages, decoded neighbour maps, planning
/// grids: up to tens of MB, made and freed every few seconds) would otherwise stay
/// resident after they are freed: glibc raises its mmap threshold to the largest buffer
/// freed so far and serves the next ones from its per-thread arenas, which keep the pages.
/// Over a 30-minute team run the managers' RSS crept up 10-15 %, and heaptrack found no
/// leak and a peak live heap of 30 MB in 100 MB RSS. So buffers of kMmapThreshold and more are
/// mmap'ed (back to the system on free), and every `period_s` the free pages left in the
/// arenas are returned too (malloc_trim). A manager's worker threads had made 15 arenas,
/// each keeping its own partly used pages: from construction on, the threads share at
/// most kMaxArenas (arenas made before stay).
///
/// Process-wide: one per manager is enough, more are harmless.
class HeapTrimmer {
 public:
  static constexpr int kMmapThreshold = 256 * 1024;
  static constexpr int kMaxArenas = 2;

  HeapTrimmer(ros::NodeHandle nh, double period_s);

  /// Returns the arenas' free pages now: after a known transient peak (one evaluation of
  /// roam/GroundTruthMetrics), so that the process does not sit at the peak until the
  /// next period.
  static void trimNow();

 private:
  ros::WallTimer timer_;
};

}  // namespace roam

#endif
