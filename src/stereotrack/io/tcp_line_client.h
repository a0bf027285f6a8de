#pragma once

// JSON lines to a TCP server (the arm controller listening on host:port), never blocking the
// caller: the connection is made without waiting and retried at most every `retry_s` seconds
// while the server is away; a line the socket cannot take whole right now is dropped (and
// counted); a peer that closed is noticed on the next send and reconnected later.

#include <string>

namespace stereotrack {

class TcpLineClient {
 public:
  // Throws Error unless `host` is an IPv4 address and 0 < port < 65536.
  TcpLineClient(const std::string& host, int port, double retry_s = 0.5);
  ~TcpLineClient();
  TcpLineClient(const TcpLineClient&) = delete;
  TcpLineClient& operator=(const TcpLineClient&) = delete;

  // Sends `line` plus '\n'; false if it was dropped.
  bool Send(const std::string& line);

  bool connected() const { return connected_; }
  int dropped() const { return dropped_; }
  int connections() const { return connections_; }

 private:
  void StartConnect();
  void Close();

  std::string host_;
  int port_;
  double retry_s_;
  int fd_ = -1;
  bool connected_ = false;
  double last_try_s_ = -1e9;
  int dropped_ = 0;
  int connections_ = 0;
};

}  // namespace stereotrack
