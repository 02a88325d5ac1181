#include "roam_peer_sync/master_address.h"

#include <cctype>
#include <stdexcept>

namespace roam {
namespace peer_sync {

MasterAddress parseMasterUri(const std::string& uri) {
  const std::string scheme = "http://";
  auto bad = [&uri](const std::string& why) { throw std::invalid_argument("master URI '" + uri + "': " + why); };
  if (uri.compare(0, scheme.size(), scheme) != 0) bad("must start with http://");
  std::string rest = uri.substr(scheme.size());
  if (!rest.empty() && rest.back() == '/') rest.pop_back();
  const size_t colon = rest.rfind(':');
  if (colon == std::string::npos) bad("needs a port (http://host:port)");
  MasterAddress address;
  address.host = rest.substr(0, colon);
  const std::string port = rest.substr(colon + 1);
  if (address.host.empty()) bad("has no host");
  for (char c : address.host)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) bad("host has a bad character");
  if (port.empty() || port.size() > 5) bad("bad port");
  for (char c : port)
    if (!std::isdigit(static_cast<unsigned char>(c))) bad("bad port");
  address.port = std::stoi(port);
  if (address.port < 1 || address.port > 65535) bad("port out of range 1-65535");
  return address;
}

}  // namespace peer_sync
}  // namespace roam
