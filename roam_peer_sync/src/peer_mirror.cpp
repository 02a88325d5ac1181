#include "roam_peer_sync/peer_mirror.h"

#include <map>

namespace roam {
namespace peer_sync {

PeerMirror::PeerMirror(TeamMember peer, std::string caller_prefix, TopicFilter filter, double link_timeout_s,
                       std::unique_ptr<MasterClient> peer_master, std::unique_ptr<MasterClient> local_master)
    : peer_(std::move(peer)),
      caller_prefix_(std::move(caller_prefix)),
      filter_(std::move(filter)),
      link_(link_timeout_s),
      peer_master_(std::move(peer_master)),
      local_master_(std::move(local_master)) {}

RegistrationSet PeerMirror::wantedRegistrations() {
  const TopicPublishers publishers = peer_master_->publishers();
  const TopicTypes types = peer_master_->topicTypes();
  std::map<std::string, std::string> uris;  // a node publishing several topics is looked up once
  RegistrationSet wanted;
  for (const auto& [topic, nodes] : publishers) {
    if (!filter_.accepts(peer_.id, topic)) continue;
    const auto type = types.find(topic);
    if (type == types.end()) continue;  // registered between the two calls: the next poll has it
    for (const std::string& node : nodes) {
      auto uri = uris.find(node);
      if (uri == uris.end()) uri = uris.emplace(node, peer_master_->lookupNode(node)).first;
      wanted.insert({topic, type->second, caller_prefix_ + node, uri->second});
    }
  }
  return wanted;
}

PeerPoll PeerMirror::poll(Clock::time_point now) {
  PeerPoll result;
  RegistrationSet wanted;
  try {
    wanted = wantedRegistrations();
  } catch (const MasterApiError& e) {
    // Any failed call, a lookupNode of a node that just left included, is one silent
    // poll: only link_timeout of silence takes the peer's topics down.
    result.unreachable = last_error_ = e.what();
    result.change = link_.silent(now);
    if (!link_.up()) apply(diffRegistrations(mirrored_, {}), result);
    return result;
  }
  last_error_.clear();
  result.change = link_.answered(now);
  apply(diffRegistrations(mirrored_, wanted), result);
  return result;
}

void PeerMirror::apply(const RegistrationDiff& diff, PeerPoll& poll) {
  // A failed local call leaves mirrored_ as it is, so the next poll's diff retries it.
  auto attempt = [&poll](const auto& call, size_t& done) {
    try {
      call();
      ++done;
    } catch (const MasterApiError& e) {
      poll.failures.push_back(e.what());
    }
  };
  for (const Registration& r : diff.removed)
    attempt([&] { local_master_->unregisterPublisher(r); mirrored_.erase(r); }, poll.unregistered);
  for (const Registration& r : diff.added)
    attempt([&] { local_master_->registerPublisher(r); mirrored_.insert(r); }, poll.registered);
}

PeerPoll PeerMirror::clear() {
  PeerPoll result;
  apply(diffRegistrations(mirrored_, {}), result);
  return result;
}

PeerStatus PeerMirror::status() const {
  PeerStatus s;
  s.id = peer_.id;
  s.master_uri = peer_.master_uri;
  s.up = link_.up();
  std::set<std::string> topics;
  for (const Registration& r : mirrored_) topics.insert(r.topic);
  s.topics = topics.size();
  s.registrations = mirrored_.size();
  s.last_contact = link_.lastContact();
  s.last_error = last_error_;
  return s;
}

}  // namespace peer_sync
}  // namespace roam
