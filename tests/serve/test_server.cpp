// The server's frame delivery with a stalled viewer beside a live one (label `threads`: TSan
// watches the senders). A viewer whose tab stopped reading (a laptop asleep) must not hold up the
// others, and the server must still stop.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <civetweb.h>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "serve/server.hpp"

using namespace rbcx;
using clock_type = std::chrono::steady_clock;

namespace {

// A WebSocket handshake on a raw socket that is then never read: its receive window fills and
// the server's writes to it block.
int stalled_viewer(int port, const std::string& token) {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  const int small = 4096;
  setsockopt(s, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) return -1;
  const std::string req = "GET /ws?token=" + token +
                          " HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                          "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
  if (write(s, req.data(), req.size()) != static_cast<ssize_t>(req.size())) return -1;
  return s;
}

std::atomic<int> received{0};
extern "C" int count_frames(mg_connection*, int bits, char*, size_t, void*) {
  if ((bits & 0x0f) == MG_WEBSOCKET_OPCODE_BINARY) ++received;
  return 1;
}
extern "C" void closed(const mg_connection*, void*) {}

bool wait_for(const std::function<bool()>& ok, double seconds) {
  const auto end = clock_type::now() + std::chrono::duration<double>(seconds);
  while (!ok()) {
    if (clock_type::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace

TEST(Server, AStalledViewerHoldsUpNoOtherAndTheServerStillStops) {
  serve::ServerOptions o;
  o.port = 0;
  o.token = "0123456789abcdef0123456789abcdef";
  o.page = "<html></html>";
  auto server = std::make_unique<serve::Server>(o, [] { return std::string("{}"); });
  const int stalled = stalled_viewer(server->port(), o.token);
  ASSERT_GE(stalled, 0);
  char err[256] = {};
  mg_connection* live = mg_connect_websocket_client("127.0.0.1", server->port(), 0, err, sizeof err,
                                                    ("/ws?token=" + o.token).c_str(), nullptr, count_frames, closed, nullptr);
  ASSERT_NE(live, nullptr) << err;
  ASSERT_TRUE(wait_for([&] { return server->clients() == 2; }, 10));
  // 1 MB frames, 50 of them over about a second: the stalled viewer's buffers are full after a
  // few, and a sender shared by both would then wait in its write while the live one starves.
  const auto frame = std::make_shared<const std::vector<std::uint8_t>>(1 << 20, std::uint8_t{7});
  for (int k = 0; k < 50; ++k) {
    server->publish(frame);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // The live viewer gets the newest frames as they come (frames may drop, none queue).
  EXPECT_TRUE(wait_for([&] { return received.load() >= 25; }, 5)) << received.load() << " frames reached the live viewer";
  RecordProperty("live_frames", std::to_string(received.load()));
  mg_close_connection(live);
  // Stopping waits for the stalled viewer's sender a few write timeouts (5 s each) at most.
  const auto t0 = clock_type::now();
  server.reset();
  const double stop_s = std::chrono::duration<double>(clock_type::now() - t0).count();
  EXPECT_LT(stop_s, 15.0);
  RecordProperty("stop_seconds", std::to_string(stop_s));
  close(stalled);
}

// A script that polls /status every second or two over one kept-alive connection (node's fetch
// does) must find it still open: the server keeps an idle connection 5 s and says so in every
// answer, where civetweb's default closed it after 0.5 s and the next request met a closed socket.
TEST(Server, AKeptAliveConnectionOutlastsAPollersPauseAndSaysHowLong) {
  serve::ServerOptions o;
  o.port = 0;
  o.token = "0123456789abcdef0123456789abcdef";
  o.page = "<html></html>";
  serve::Server server(o, [] { return std::string("{\"steps\":7}"); });
  char err[256] = {};
  mg_connection* c = mg_connect_client("127.0.0.1", server.port(), 0, err, sizeof err);
  ASSERT_NE(c, nullptr) << err;
  for (int k = 0; k < 2; ++k) {
    if (k == 1) std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    mg_printf(c, "GET /status?token=%s HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: keep-alive\r\n\r\n", o.token.c_str());
    ASSERT_GE(mg_get_response(c, err, sizeof err, 5000), 0) << "request " << k << ": " << err;
    const mg_response_info* ri = mg_get_response_info(c);
    EXPECT_EQ(ri->status_code, 200);
    std::string keep_alive;
    for (int h = 0; h < ri->num_headers; ++h)
      if (std::string(ri->http_headers[h].name) == "Keep-Alive") keep_alive = ri->http_headers[h].value;
    EXPECT_EQ(keep_alive, "timeout=5");
    std::string body(static_cast<std::size_t>(ri->content_length), '\0');
    ASSERT_EQ(mg_read(c, body.data(), body.size()), static_cast<int>(body.size()));
    EXPECT_EQ(body, "{\"steps\":7}");
  }
  mg_close_connection(c);
}
