#include "ssmi_planner/follower_contacts.h"

#include <algorithm>
#include <limits>

namespace roam {

FollowerContacts::Contact* FollowerContacts::find(const Eigen::Vector2d& point) {
  for (Contact& c : contacts_)
    if ((c.point - point).norm() < 1e-6) return &c;
  return nullptr;
}

void FollowerContacts::push(const Contact& contact) {
  if (capacity_ == 0) return;
  if (contacts_.size() >= capacity_) contacts_.pop_front();
  contacts_.push_back(contact);
}

void FollowerContacts::addPermanent(const Eigen::Vector2d& point) {
  if (Contact* known = find(point)) {
    known->forget_at = std::numeric_limits<double>::infinity();
    return;
  }
  push({point, std::numeric_limits<double>::infinity()});
}

bool FollowerContacts::addTemporary(const Eigen::Vector2d& point, double now, double lifetime) {
  if (Contact* known = find(point)) {
    known->forget_at = std::max(known->forget_at, now + lifetime);
    return false;
  }
  push({point, now + lifetime});
  return true;
}

bool FollowerContacts::expire(double now) {
  const size_t before = contacts_.size();
  contacts_.erase(std::remove_if(contacts_.begin(), contacts_.end(),
                                 [&](const Contact& c) { return c.forget_at <= now; }),
                  contacts_.end());
  return contacts_.size() != before;
}

std::vector<Eigen::Vector2d> FollowerContacts::points() const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(contacts_.size());
  for (const Contact& c : contacts_) out.push_back(c.point);
  return out;
}

}  // namespace roam
