#include "stereotrack/io/tcp_line_server.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <string>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// A client socket connected to the server; `receive_buffer` > 0 shrinks its receive buffer
// (set before connecting, so the window is small from the start).
int Connect(int port, int receive_buffer = 0) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (receive_buffer > 0) {
    setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof(receive_buffer));
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
  EXPECT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
  return fd;
}

// Reads until `count` newlines have arrived.
std::string ReadLines(int fd, int count) {
  std::string text;
  char buffer[4096];
  while (std::count(text.begin(), text.end(), '\n') < count) {
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    text.append(buffer, n);
  }
  return text;
}

TEST(TcpLineServer, EveryClientGetsEveryLineOnLoopback) {
  TcpLineServer server(0);
  ASSERT_GT(server.port(), 0);
  const int a = Connect(server.port());
  const int b = Connect(server.port());
  server.Broadcast("{\"frame\":0}");
  server.Broadcast("{\"frame\":1}");
  EXPECT_EQ(server.clients(), 2);
  EXPECT_EQ(ReadLines(a, 2), "{\"frame\":0}\n{\"frame\":1}\n");
  EXPECT_EQ(ReadLines(b, 2), "{\"frame\":0}\n{\"frame\":1}\n");
  close(a);
  close(b);
}

TEST(TcpLineServer, GoneAndSlowClientsAreDroppedWithoutBlocking) {
  TcpLineServer server(0);
  const int gone = Connect(server.port());
  const int slow = Connect(server.port(), 4096);
  const int reader = Connect(server.port());
  server.Broadcast("hello");
  ASSERT_EQ(server.clients(), 3);
  close(gone);
  // The closed client's socket errors on a later send; the one that never reads fills its
  // buffers. Neither stops the others.
  const std::string line(64 * 1024, 'x');
  int received = 0;
  for (int i = 0; i < 5000 && server.clients() > 1; ++i) {
    server.Broadcast(line);
    received += static_cast<int>(ReadLines(reader, 1).size());
  }
  EXPECT_EQ(server.clients(), 1);
  EXPECT_EQ(server.dropped(), 2);
  EXPECT_GT(received, 0);
  close(slow);
  close(reader);
}

TEST(TcpLineServer, ABadAddressIsAClearError) {
  EXPECT_THROW(TcpLineServer(0, "localhost:80"), Error);
  TcpLineServer first(0);
  EXPECT_THROW(TcpLineServer(first.port()), Error);
}

}  // namespace
}  // namespace stereotrack
