#pragma once

// The one output layer of every pipeline's stream: each result line (JSON) goes to every output
// the user asked for — a JSON-lines file (flushed per line, so an interrupted run leaves whole
// lines; LineFile), TCP clients of a server, a TCP server we connect to, UDP datagrams, a serial
// port (8N1). None of them may stall tracking: network and serial outputs drop what they cannot
// send now and count it.

#include <memory>
#include <string>

#include "stereotrack/io/line_file.h"
#include "stereotrack/io/serial_line_port.h"
#include "stereotrack/io/tcp_line_client.h"
#include "stereotrack/io/tcp_line_server.h"
#include "stereotrack/io/udp_line_sender.h"

namespace stereotrack {

struct LineOutputOptions {
  /// JSON-lines file (empty: none).
  std::string jsonl;
  /// Serve to TCP clients on tcp_host:tcp_port (-1: off, 0: any free port).
  int tcp_port = -1;
  std::string tcp_host = "127.0.0.1";
  /// Connect to a server at HOST:PORT (empty: off).
  std::string tcp_connect;
  /// Send datagrams to HOST:PORT (empty: off).
  std::string udp;
  /// Serial port (empty: off) and its baud rate.
  std::string serial;
  int baud = 115200;
};

class LineOutputs {
 public:
  // Opens every output asked for; throws UsageError for a malformed address and Error naming
  // the file, port or address that cannot be opened.
  explicit LineOutputs(const LineOutputOptions& options);

  void Send(const std::string& line);
  // Flushes and closes the file (the network outputs close with the object).
  void Close();

  int lines() const { return lines_; }
  const TcpLineServer* server() const { return server_.get(); }
  const TcpLineClient* client() const { return client_.get(); }
  const UdpLineSender* udp() const { return udp_.get(); }
  const SerialLinePort* serial() const { return serial_.get(); }

 private:
  std::unique_ptr<LineFile> jsonl_;
  std::unique_ptr<TcpLineServer> server_;
  std::unique_ptr<TcpLineClient> client_;
  std::unique_ptr<UdpLineSender> udp_;
  std::unique_ptr<SerialLinePort> serial_;
  int lines_ = 0;
};

}  // namespace stereotrack
