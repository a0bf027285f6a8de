#include "stereotrack/io/udp_line_sender.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "stereotrack/io/ipv4_address.h"
#include "stereotrack/util/error.h"

namespace stereotrack {

UdpLineSender::UdpLineSender(const std::string& host, int port)
    : address_(Ipv4Address(host, port, "UDP")) {
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  THROW_CHECK(fd_ >= 0, "UDP {}:{}: no socket ({})", host, port, std::strerror(errno));
}

UdpLineSender::~UdpLineSender() {
  if (fd_ >= 0) close(fd_);
}

bool UdpLineSender::Send(const std::string& line) {
  const std::string datagram = line + '\n';
  const ssize_t sent = sendto(fd_,
                              datagram.data(),
                              datagram.size(),
                              MSG_DONTWAIT,
                              reinterpret_cast<const sockaddr*>(&address_),
                              sizeof(address_));
  // A refused port (ICMP from an earlier datagram) shows as ECONNREFUSED: dropped like the rest.
  if (sent != static_cast<ssize_t>(datagram.size())) {
    ++dropped_;
    return false;
  }
  ++sent_;
  return true;
}

}  // namespace stereotrack
