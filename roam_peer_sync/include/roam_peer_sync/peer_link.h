#ifndef ROAM_PEER_SYNC_PEER_LINK_H
#define ROAM_PEER_SYNC_PEER_LINK_H

#include <chrono>
#include <optional>

namespace roam {
namespace peer_sync {

using Clock = std::chrono::steady_clock;

/// Whether a peer master counts as reachable. A link is up from the first answer
/// until the master has not answered for `link_timeout`: one lost poll over Wi-Fi
/// must not tear down and rebuild every connection, a dead robot must not leave
/// subscribers waiting on its publishers for ever.
class PeerLink {
 public:
  enum class Change { none, came_up, went_down };

  explicit PeerLink(double link_timeout_s) : timeout_(std::chrono::duration<double>(link_timeout_s)) {}

  /// The peer master answered at `now`.
  Change answered(Clock::time_point now);
  /// A poll at `now` got no usable answer.
  Change silent(Clock::time_point now);

  bool up() const { return up_; }
  /// The time of the last answer; none before the first.
  std::optional<Clock::time_point> lastContact() const { return last_contact_; }

 private:
  std::chrono::duration<double> timeout_;
  bool up_ = false;
  std::optional<Clock::time_point> last_contact_;
};

}  // namespace peer_sync
}  // namespace roam

#endif
