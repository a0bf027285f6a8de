#include "stereotrack/io/tcp_line_client.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// A listening socket on loopback standing for the arm controller.
struct Listener {
  int fd = -1;
  int port = 0;
  bool bound = false;

  // On `at` (0: any free port).
  explicit Listener(int at = 0) {
    fd = socket(AF_INET, SOCK_STREAM, 0);
    const int yes = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<uint16_t>(at));
    inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
    bound = bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
    EXPECT_EQ(listen(fd, 4), 0);
    socklen_t length = sizeof(address);
    getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
    port = ntohs(address.sin_port);
  }
  ~Listener() { close(fd); }
  // A connection within 2 s, or -1.
  int Accept() const {
    pollfd p{fd, POLLIN, 0};
    return poll(&p, 1, 2000) == 1 ? accept(fd, nullptr, nullptr) : -1;
  }
};

std::string ReadFor(int fd, int timeout_ms) {
  std::string text;
  char buffer[4096];
  pollfd p{fd, POLLIN, 0};
  while (poll(&p, 1, timeout_ms) == 1) {
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    text.append(buffer, n);
    timeout_ms = 50;
  }
  return text;
}

// Sends until the connection (made without waiting) is up and a line went out.
void SendUntilConnected(TcpLineClient& client, const std::string& line) {
  for (int i = 0; i < 200 && !client.Send(line); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

TEST(TcpLineClient, DeliversLinesToTheController) {
  Listener controller;
  TcpLineClient client("127.0.0.1", controller.port, 0.0);
  SendUntilConnected(client, "{\"n\":0}");
  const int peer = controller.Accept();
  ASSERT_GE(peer, 0);
  EXPECT_TRUE(client.Send("{\"n\":1}"));
  EXPECT_EQ(ReadFor(peer, 500), "{\"n\":0}\n{\"n\":1}\n");
  EXPECT_EQ(client.connections(), 1);
  close(peer);
}

// The controller is not there yet, then comes, goes, and comes back: lines meanwhile are
// dropped, never waited for, and the client reconnects by itself.
TEST(TcpLineClient, ReconnectsToAControllerThatComesAndGoes) {
  int port = 0;
  {
    Listener probe;
    port = probe.port;
  }  // closed: nobody listens on `port` now
  TcpLineClient client("127.0.0.1", port, 0.0);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(client.Send("lost"));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  EXPECT_EQ(client.dropped(), 50);
  for (int round = 0; round < 2; ++round) {
    // A new controller on the same port.
    Listener controller(port);
    if (!controller.bound) GTEST_SKIP() << "port " << port << " was taken meanwhile";
    SendUntilConnected(client, "hello");
    const int peer = controller.Accept();
    ASSERT_GE(peer, 0);
    EXPECT_EQ(ReadFor(peer, 500).substr(0, 6), "hello\n");
    close(peer);  // the controller goes away; the client notices on a send soon after
    for (int i = 0; i < 200 && client.connected(); ++i) {
      client.Send("noticed?");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_FALSE(client.connected());
  }
  EXPECT_GE(client.connections(), 2);
}

TEST(TcpLineClient, BadAddressesSayWhatIsWrong) {
  EXPECT_THROW(TcpLineClient("localhost", 5000), Error);
  EXPECT_THROW(TcpLineClient("127.0.0.1", 0), Error);
}

}  // namespace
}  // namespace stereotrack
