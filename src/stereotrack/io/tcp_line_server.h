#pragma once

// A TCP server that streams lines of text (JSON lines) to every client that connects: bound to
// loopback unless told otherwise, it never blocks the caller. New clients are accepted and
// lines sent with non-blocking calls on each Broadcast; a client that has gone, or that reads so
// slowly that a line does not fit in its socket buffer, is dropped (and counted), never waited
// for.

#include <cstdint>
#include <string>
#include <vector>

namespace stereotrack {

class TcpLineServer {
 public:
  // Listens on host:port (port 0: any free port; see port()). Throws Error naming the address if
  // it cannot bind or listen.
  explicit TcpLineServer(int port, const std::string& host = "127.0.0.1");
  ~TcpLineServer();
  TcpLineServer(const TcpLineServer&) = delete;
  TcpLineServer& operator=(const TcpLineServer&) = delete;

  int port() const { return port_; }
  // Accepts waiting clients, then sends `line` plus '\n' to each.
  void Broadcast(const std::string& line);
  int clients() const { return static_cast<int>(clients_.size()); }
  int dropped() const { return dropped_; }

 private:
  void Accept();

  int listener_ = -1;
  int port_ = 0;
  std::vector<int> clients_;
  int dropped_ = 0;
};

}  // namespace stereotrack
