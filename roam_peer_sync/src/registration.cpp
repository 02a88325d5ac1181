#include "roam_peer_sync/registration.h"

#include <algorithm>
#include <iterator>

namespace roam {
namespace peer_sync {

RegistrationDiff diffRegistrations(const RegistrationSet& current, const RegistrationSet& wanted) {
  RegistrationDiff diff;
  std::set_difference(current.begin(), current.end(), wanted.begin(), wanted.end(), std::back_inserter(diff.removed));
  std::set_difference(wanted.begin(), wanted.end(), current.begin(), current.end(), std::back_inserter(diff.added));
  return diff;
}

}  // namespace peer_sync
}  // namespace roam
