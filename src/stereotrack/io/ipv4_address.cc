#include "stereotrack/io/ipv4_address.h"

#include <arpa/inet.h>

#include "stereotrack/util/error.h"
#include "stereotrack/util/parse.h"

namespace stereotrack {

std::pair<std::string, int> ParseHostPort(const std::string& text, const std::string& flag) {
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    throw UsageError(fmt::format("{} {}: expected HOST:PORT, e.g. 127.0.0.1:5000", flag, text));
  }
  return {text.substr(0, colon), ParseInt(text.substr(colon + 1), flag + " port")};
}

sockaddr_in Ipv4Address(const std::string& host, int port, const std::string& what) {
  THROW_CHECK(port > 0 && port <= 65535, "{}: port must be 1..65535, got {}", what, port);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  THROW_CHECK(inet_pton(AF_INET, host.c_str(), &address.sin_addr) == 1,
              "{}: '{}' is not an IPv4 address (e.g. 127.0.0.1)",
              what,
              host);
  return address;
}

}  // namespace stereotrack
