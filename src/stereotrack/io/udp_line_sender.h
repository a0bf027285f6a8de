#pragma once

// Lines of text (JSON lines) as UDP datagrams to host:port, one line plus '\n' per datagram,
// never blocking: a datagram the socket cannot take now, or one too long for UDP, is dropped
// and counted. Nobody need listen; UDP says nothing either way.

#include <netinet/in.h>

#include <string>

namespace stereotrack {

class UdpLineSender {
 public:
  // Throws Error unless host is an IPv4 address and 0 < port < 65536, or if no socket opens.
  UdpLineSender(const std::string& host, int port);
  ~UdpLineSender();
  UdpLineSender(const UdpLineSender&) = delete;
  UdpLineSender& operator=(const UdpLineSender&) = delete;

  // Sends `line` plus '\n'; false if it was dropped.
  bool Send(const std::string& line);

  int sent() const { return sent_; }
  int dropped() const { return dropped_; }

 private:
  int fd_ = -1;
  sockaddr_in address_{};
  int sent_ = 0;
  int dropped_ = 0;
};

}  // namespace stereotrack
