#include "stereotrack/io/line_outputs.h"

#include <spdlog/spdlog.h>

#include "stereotrack/io/ipv4_address.h"
#include "stereotrack/util/error.h"

namespace stereotrack {

LineOutputs::LineOutputs(const LineOutputOptions& options) {
  if (!options.jsonl.empty()) {
    jsonl_ = std::make_unique<LineFile>(options.jsonl, "--jsonl " + options.jsonl);
  }
  if (options.tcp_port >= 0) {
    server_ = std::make_unique<TcpLineServer>(options.tcp_port, options.tcp_host);
    spdlog::info("serving JSON lines on {}:{}", options.tcp_host, server_->port());
  }
  if (!options.tcp_connect.empty()) {
    const auto [host, port] = ParseHostPort(options.tcp_connect, "--tcp-connect");
    client_ = std::make_unique<TcpLineClient>(host, port);
  }
  if (!options.udp.empty()) {
    const auto [host, port] = ParseHostPort(options.udp, "--udp");
    udp_ = std::make_unique<UdpLineSender>(host, port);
  }
  if (!options.serial.empty()) {
    serial_ = std::make_unique<SerialLinePort>(options.serial, options.baud);
  }
}

void LineOutputs::Send(const std::string& line) {
  ++lines_;
  if (jsonl_) jsonl_->Write(line);
  if (server_) server_->Broadcast(line);
  if (client_) client_->Send(line);
  if (udp_) udp_->Send(line);
  if (serial_) {
    const bool was = serial_->connected();
    serial_->Send(line);
    if (was && !serial_->connected()) {
      spdlog::warn("serial port {} is gone; lines are dropped until it is back", serial_->path());
    }
  }
}

void LineOutputs::Close() {
  if (jsonl_) jsonl_->Close();
}

}  // namespace stereotrack
