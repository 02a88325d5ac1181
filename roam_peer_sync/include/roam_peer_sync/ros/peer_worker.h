#ifndef ROAM_PEER_SYNC_ROS_PEER_WORKER_H
#define ROAM_PEER_SYNC_ROS_PEER_WORKER_H

#include "roam_peer_sync/peer_mirror.h"
#include "semantic_octomap/ros/reason_throttle.h"

#include <condition_variable>
#include <mutex>
#include <thread>

namespace roam {
namespace peer_sync {

/// Polls one peer in a thread of its own, so a peer whose calls time out never delays
/// the others, and logs what each poll changed.
class PeerWorker {
 public:
  PeerWorker(std::unique_ptr<PeerMirror> mirror, double poll_period_s);
  ~PeerWorker();

  PeerStatus status() const;
  /// Stops polling and removes the peer's registrations from the local master.
  void stop();

 private:
  void run();
  void log(const PeerPoll& poll, const PeerStatus& status);

  std::unique_ptr<PeerMirror> mirror_;
  std::chrono::duration<double> period_;
  ReasonThrottle throttle_{10.0};
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  PeerStatus status_;
  std::thread thread_;
};

}  // namespace peer_sync
}  // namespace roam

#endif
