#ifndef SSMI_PLANNER_FOLLOWER_CONTACTS_H
#define SSMI_PLANNER_FOLLOWER_CONTACTS_H

#include <Eigen/Core>

#include <cstddef>
#include <deque>
#include <vector>

namespace roam {

/// The obstacles a path follower found by driving, for its own motion checks and for the
/// planner (roam/FollowerStatus.contacts): points where the base stalled against
/// something no sensor shows (permanent: nothing else will ever report them), and cells
/// it stood off in front of (temporary: they come from the map and the obstacle layer,
/// which see them again while they are there; kept for ever, a robot standing next to the
/// team's start, or noise near the base, would leave its start area blocked after the
/// others drove off, and a team test's robot stood there for 40 s).
///
/// At most `capacity` points are kept; the oldest goes first. Points closer than 1 µm to
/// a kept one are not added twice (a temporary one is renewed instead).
class FollowerContacts {
 public:
  explicit FollowerContacts(std::size_t capacity = 300) : capacity_(capacity) {}

  /// A contact the base stalled against: kept until pushed out by newer ones.
  void addPermanent(const Eigen::Vector2d& point);
  /// An obstacle the base stood off in front of, seen at time `now` [s]: forgotten at
  /// now + lifetime unless added again. Returns whether it is new.
  bool addTemporary(const Eigen::Vector2d& point, double now, double lifetime);
  /// Forgets the temporary points due by `now`; returns whether any went.
  bool expire(double now);
  std::vector<Eigen::Vector2d> points() const;
  std::size_t size() const { return contacts_.size(); }
  bool empty() const { return contacts_.empty(); }

 private:
  struct Contact {
    Eigen::Vector2d point;
    double forget_at;  ///< +inf: permanent
  };
  Contact* find(const Eigen::Vector2d& point);
  void push(const Contact& contact);

  std::size_t capacity_;
  std::deque<Contact> contacts_;
};

}  // namespace roam

#endif
