#include "stereotrack/io/tcp_line_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "stereotrack/util/error.h"

namespace stereotrack {

TcpLineServer::TcpLineServer(int port, const std::string& host) {
  THROW_CHECK(port >= 0 && port <= 65535, "TCP port must be 0..65535, got {}", port);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  THROW_CHECK(inet_pton(AF_INET, host.c_str(), &address.sin_addr) == 1,
              "TCP: '{}' is not an IPv4 address (e.g. 127.0.0.1, or 0.0.0.0 for all)",
              host);
  listener_ = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  THROW_CHECK(listener_ >= 0, "TCP: cannot create a socket: {}", std::strerror(errno));
  const int yes = 1;
  setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  if (bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 ||
      listen(listener_, 16) != 0) {
    const std::string problem = std::strerror(errno);
    close(listener_);
    throw Error(fmt::format("TCP: cannot listen on {}:{}: {}", host, port, problem));
  }
  socklen_t length = sizeof(address);
  getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
}

TcpLineServer::~TcpLineServer() {
  for (int client : clients_) close(client);
  if (listener_ >= 0) close(listener_);
}

void TcpLineServer::Accept() {
  while (true) {
    const int client = accept4(listener_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (client < 0) return;  // none waiting (EAGAIN) or a transient error: try next time
    clients_.push_back(client);
  }
}

void TcpLineServer::Broadcast(const std::string& line) {
  Accept();
  const std::string message = line + '\n';
  std::vector<int> kept;
  for (int client : clients_) {
    // All or nothing: a partial line would corrupt the stream, so a client that cannot take
    // the whole line now is dropped.
    const ssize_t sent = send(client, message.data(), message.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (sent == static_cast<ssize_t>(message.size())) {
      kept.push_back(client);
    } else {
      close(client);
      ++dropped_;
    }
  }
  clients_ = std::move(kept);
}

}  // namespace stereotrack
