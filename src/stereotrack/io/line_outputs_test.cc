// The output layer on real files and real loopback sockets: every line to the file, to UDP and
// to a TCP client; bad addresses and files named in the message.

#include "stereotrack/io/line_outputs.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "stereotrack/io/ipv4_address.h"
#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// A UDP socket bound to a free loopback port.
int BoundUdpSocket(int* port) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address = Ipv4Address("127.0.0.1", 1, "test");
  address.sin_port = 0;
  EXPECT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
  socklen_t length = sizeof(address);
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  *port = ntohs(address.sin_port);
  return fd;
}

std::vector<std::string> ReceiveDatagrams(int fd) {
  std::vector<std::string> datagrams;
  char buffer[65536];
  pollfd p{fd, POLLIN, 0};
  while (poll(&p, 1, 200) == 1) {
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    datagrams.emplace_back(buffer, n);
  }
  return datagrams;
}

TEST(LineOutputs, EveryLineToTheFileUdpAndTcp) {
  TestFolder folder;
  int udp_port = 0;
  const int udp = BoundUdpSocket(&udp_port);
  LineOutputOptions options;
  options.jsonl = folder / "lines.jsonl";
  options.udp = "127.0.0.1:" + std::to_string(udp_port);
  options.tcp_port = 0;
  LineOutputs outputs(options);
  ASSERT_NE(outputs.server(), nullptr);
  const int tcp = socket(AF_INET, SOCK_STREAM, 0);
  const sockaddr_in server = Ipv4Address("127.0.0.1", outputs.server()->port(), "test");
  ASSERT_EQ(connect(tcp, reinterpret_cast<const sockaddr*>(&server), sizeof(server)), 0);
  for (int k = 0; k < 20; ++k) outputs.Send("{\"frame\":" + std::to_string(k) + "}");
  outputs.Close();
  EXPECT_EQ(outputs.lines(), 20);

  std::ifstream file(options.jsonl);
  std::string line;
  int lines = 0;
  while (std::getline(file, line)) EXPECT_EQ(line, "{\"frame\":" + std::to_string(lines++) + "}");
  EXPECT_EQ(lines, 20);

  const std::vector<std::string> datagrams = ReceiveDatagrams(udp);
  ASSERT_EQ(datagrams.size(), 20u);
  EXPECT_EQ(datagrams[7], "{\"frame\":7}\n");
  EXPECT_EQ(outputs.udp()->sent(), 20);

  std::string text;
  char buffer[4096];
  while (std::count(text.begin(), text.end(), '\n') < 20) {
    const ssize_t n = recv(tcp, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    text.append(buffer, n);
  }
  EXPECT_EQ(text.substr(0, 12), "{\"frame\":0}\n");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 20);
  close(tcp);
  close(udp);
}

TEST(LineOutputs, UdpToNobodyNeverBlocks) {
  int port = 0;
  close(BoundUdpSocket(&port));  // a port nobody listens on now
  UdpLineSender sender("127.0.0.1", port);
  for (int k = 0; k < 100; ++k) sender.Send("x");
  EXPECT_EQ(sender.sent() + sender.dropped(), 100);
}

TEST(LineOutputs, BadAddressesAndFilesAreNamed) {
  LineOutputOptions options;
  options.udp = "localhost";
  EXPECT_THROW(LineOutputs{options}, UsageError);
  options.udp = "not-an-ip:5000";
  try {
    LineOutputs outputs(options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not-an-ip"), std::string::npos) << e.what();
  }
  options.udp.clear();
  options.jsonl = "/no/such/folder/lines.jsonl";
  try {
    LineOutputs outputs(options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--jsonl /no/such/folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stereotrack
