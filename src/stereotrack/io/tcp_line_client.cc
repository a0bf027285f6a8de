#include "stereotrack/io/tcp_line_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>

#include "stereotrack/io/ipv4_address.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/timing.h"

namespace stereotrack {
TcpLineClient::TcpLineClient(const std::string& host, int port, double retry_s)
    : host_(host), port_(port), retry_s_(retry_s) {
  Ipv4Address(host, port, "TCP");  // checks both
  StartConnect();
}

TcpLineClient::~TcpLineClient() { Close(); }

void TcpLineClient::Close() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  connected_ = false;
}

void TcpLineClient::StartConnect() {
  Close();
  last_try_s_ = SteadySeconds();
  fd_ = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) return;
  const sockaddr_in address = Ipv4Address(host_, port_, "TCP");
  if (connect(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0) {
    connected_ = true;
    ++connections_;
  } else if (errno != EINPROGRESS) {
    Close();
  }
}

bool TcpLineClient::Send(const std::string& line) {
  if (fd_ >= 0 && !connected_) {
    // A connect in progress: done, failed, or still waiting (then this line is dropped).
    pollfd p{fd_, POLLOUT, 0};
    if (poll(&p, 1, 0) == 1) {
      int error = 0;
      socklen_t length = sizeof(error);
      getsockopt(fd_, SOL_SOCKET, SO_ERROR, &error, &length);
      if (error == 0) {
        connected_ = true;
        ++connections_;
      } else {
        Close();
      }
    }
  }
  if (fd_ < 0 && SteadySeconds() - last_try_s_ >= retry_s_) StartConnect();
  if (!connected_) {
    ++dropped_;
    return false;
  }
  const std::string message = line + '\n';
  const ssize_t sent = send(fd_, message.data(), message.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  if (sent == static_cast<ssize_t>(message.size())) return true;
  // Part of a line would tear the stream; a full socket or a gone peer: start again later.
  if (sent > 0 || (sent < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) Close();
  ++dropped_;
  return false;
}

}  // namespace stereotrack
