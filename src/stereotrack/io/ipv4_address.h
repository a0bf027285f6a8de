#pragma once

// IPv4 addresses for the network outputs: "HOST:PORT" as flags give them, and the socket
// address they name.

#include <netinet/in.h>

#include <string>
#include <utility>

namespace stereotrack {

// Splits "HOST:PORT" (e.g. 127.0.0.1:5000); throws UsageError naming `flag` otherwise.
std::pair<std::string, int> ParseHostPort(const std::string& text, const std::string& flag);

// The socket address of host:port; throws Error naming `what` unless host is an IPv4 address
// and 0 < port < 65536.
sockaddr_in Ipv4Address(const std::string& host, int port, const std::string& what);

}  // namespace stereotrack
