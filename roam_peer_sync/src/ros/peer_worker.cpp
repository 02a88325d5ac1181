#include "roam_peer_sync/ros/peer_worker.h"

#include <ros/console.h>

namespace roam {
namespace peer_sync {

PeerWorker::PeerWorker(std::unique_ptr<PeerMirror> mirror, double poll_period_s)
    : mirror_(std::move(mirror)), period_(poll_period_s), status_(mirror_->status()), thread_([this] { run(); }) {}

PeerWorker::~PeerWorker() { stop(); }

PeerStatus PeerWorker::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

void PeerWorker::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
  const PeerPoll cleared = mirror_->clear();
  const PeerStatus s = mirror_->status();
  ROS_INFO("peer %s: stopping, %zu registrations removed from the local master", s.id.c_str(), cleared.unregistered);
  for (const std::string& f : cleared.failures) ROS_WARN("peer %s: %s", s.id.c_str(), f.c_str());
}

void PeerWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    const PeerPoll poll = mirror_->poll(Clock::now());
    const PeerStatus s = mirror_->status();
    log(poll, s);
    lock.lock();
    status_ = s;
    wake_.wait_for(lock, period_, [this] { return stopping_; });
  }
}

void PeerWorker::log(const PeerPoll& poll, const PeerStatus& s) {
  const char* id = s.id.c_str();
  if (poll.change == PeerLink::Change::came_up)
    ROS_INFO("peer %s (%s): link up, %zu publisher registrations on %zu topics mirrored", id, s.master_uri.c_str(),
             poll.registered, s.topics);
  else if (poll.change == PeerLink::Change::went_down)
    ROS_INFO("peer %s (%s): link down (%s), %zu publisher registrations removed", id, s.master_uri.c_str(),
             poll.unreachable.c_str(), poll.unregistered);
  else if (poll.registered + poll.unregistered > 0)
    ROS_INFO("peer %s: %zu publisher registrations added, %zu removed (%zu topics mirrored)", id, poll.registered,
             poll.unregistered, s.topics);
  // A peer that is down (not started yet, out of range) is expected for long spells.
  if (!poll.unreachable.empty() && !s.up && throttle_.shouldLog("unreachable"))
    ROS_WARN("peer %s (%s) unreachable, still polling: %s", id, s.master_uri.c_str(), poll.unreachable.c_str());
  for (const std::string& f : poll.failures)
    if (throttle_.shouldLog("local master")) ROS_WARN("peer %s: local master call failed, will retry: %s", id, f.c_str());
}

}  // namespace peer_sync
}  // namespace roam
