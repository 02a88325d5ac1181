#include "roam_peer_sync/peer_link.h"

namespace roam {
namespace peer_sync {

PeerLink::Change PeerLink::answered(Clock::time_point now) {
  last_contact_ = now;
  if (up_) return Change::none;
  up_ = true;
  return Change::came_up;
}

PeerLink::Change PeerLink::silent(Clock::time_point now) {
  if (!up_ || now - *last_contact_ < timeout_) return Change::none;
  up_ = false;
  return Change::went_down;
}

}  // namespace peer_sync
}  // namespace roam
