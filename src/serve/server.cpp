#include "serve/server.hpp"

#include <civetweb.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace rbcx::serve {

namespace {

const char* const write_timeout_ms = "5000";
const int keep_alive_s = 5;

// 200 with the body, uncached (as mg_send_http_ok), saying how long the connection stays open.
void send_ok(mg_connection* c, const char* type, const std::string& body) {
  mg_response_header_start(c, 200);
  mg_response_header_add(c, "Content-Type", type, -1);
  mg_response_header_add(c, "Content-Length", std::to_string(body.size()).c_str(), -1);
  mg_response_header_add(c, "Cache-Control", "no-cache, no-store, must-revalidate, private, max-age=0", -1);
  mg_response_header_add(c, "Expires", "0", -1);
  mg_response_header_add(c, "Pragma", "no-cache", -1);
  mg_response_header_add(c, "Keep-Alive", ("timeout=" + std::to_string(keep_alive_s)).c_str(), -1);
  mg_response_header_send(c);
  mg_write(c, body.data(), body.size());
}

extern "C" int begin_request_cb(mg_connection* c) {
  return static_cast<Server*>(mg_get_request_info(c)->user_data)->on_request(c);
}
// The token was checked in begin_request already; this refuses (closes) again if not.
extern "C" int ws_connect_cb(const mg_connection* c, void* self) {
  return static_cast<Server*>(self)->authorised(mg_get_request_info(c)->query_string) ? 0 : 1;
}
extern "C" void ws_ready_cb(mg_connection* c, void* self) { static_cast<Server*>(self)->on_ready(c); }
extern "C" int ws_data_cb(mg_connection* c, int bits, char* data, size_t len, void* self) {
  return static_cast<Server*>(self)->on_data(c, bits, data, len);
}
extern "C" void ws_close_cb(const mg_connection* c, void* self) { static_cast<Server*>(self)->on_close(c); }
// civetweb's own error log goes to stderr with a prefix, as ours does.
extern "C" int log_message_cb(const mg_connection*, const char* message) {
  std::fprintf(stderr, "serve: civetweb: %s\n", message);
  return 1;
}

// The token from a query string, or "" when there is none.
std::string token_of(const char* query) {
  if (!query) return "";
  char buf[80];
  const int n = mg_get_var(query, std::strlen(query), "token", buf, sizeof buf);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
}

// What a dropped message looked like, printable and short, for the log.
std::string quoted(const char* data, std::size_t len) {
  std::string s;
  for (std::size_t i = 0; i < std::min<std::size_t>(len, 40); ++i) {
    const unsigned char ch = static_cast<unsigned char>(data[i]);
    if (ch >= 0x20 && ch < 0x7f) {
      s += static_cast<char>(ch);
    } else {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", ch);
      s += b;
    }
  }
  if (len > 40) s += "... (" + std::to_string(len) + " bytes)";
  return s;
}

}  // namespace

Server::Server(ServerOptions o, std::function<std::string()> status) : opt_(std::move(o)), status_(std::move(status)) {
  mg_init_library(MG_FEATURES_WEBSOCKET);
  if (!mg_check_feature(MG_FEATURES_WEBSOCKET)) throw std::runtime_error("serve: this civetweb was built without WebSocket");
  mg_callbacks cb{};
  cb.begin_request = begin_request_cb;
  cb.log_message = log_message_cb;
  const std::string ports = opt_.host + ":" + std::to_string(opt_.port);
  // Each open WebSocket holds one of civetweb's worker threads: room for several viewers. A write
  // to a viewer that stopped reading gives up after request_timeout_ms (civetweb's default is
  // 30 s), which bounds how long stopping the server waits for such a viewer's sender.
  // An idle kept-alive connection is closed after keep_alive_s, which every answer states
  // ("Keep-Alive: timeout="): a client that does not know it (node's fetch assumes 4 s, against
  // civetweb's default of 0.5 s) sent its next /status down a connection the server had just
  // closed, and got "other side closed".
  const std::string keep_alive_ms = std::to_string(1000 * keep_alive_s);
  const char* options[] = {"listening_ports", ports.c_str(), "num_threads", "24", "enable_keep_alive", "yes",
                           "keep_alive_timeout_ms", keep_alive_ms.c_str(), "websocket_timeout_ms", "3600000",
                           "request_timeout_ms", write_timeout_ms, nullptr};
  ctx_ = mg_start(&cb, this, options);
  if (!ctx_) {
    mg_exit_library();
    throw std::runtime_error("serve: cannot listen on " + ports + " (in use, or not an address of this machine)");
  }
  mg_server_port p[4];
  const int n = mg_get_server_ports(ctx_, 4, p);
  port_ = n > 0 ? p[0].port : opt_.port;
  mg_set_websocket_handler(ctx_, "/ws", ws_connect_cb, ws_ready_cb, ws_data_cb, ws_close_cb, this);
}

Server::~Server() {
  {
    std::lock_guard<std::mutex> g(frame_mutex_);
    stopping_ = true;
  }
  frame_cv_.notify_all();
  // Every sender ends (and stops writing) before civetweb closes the connections.
  std::vector<std::shared_ptr<Client>> all;
  {
    std::lock_guard<std::mutex> g(clients_mutex_);
    all.swap(clients_);
  }
  for (const auto& cl : all) stop_sender(*cl);
  mg_stop(ctx_);
  mg_exit_library();
}

bool Server::authorised(const char* query) const { return token_matches(token_of(query), opt_.token); }

int Server::on_request(mg_connection* c) {
  const mg_request_info* ri = mg_get_request_info(c);
  const std::string uri = ri->local_uri ? ri->local_uri : "";
  if (!authorised(ri->query_string)) {
    std::fprintf(stderr, "serve: 403 for %s %s from %s (no or wrong token)\n", ri->request_method, uri.c_str(),
                 ri->remote_addr);
    mg_send_http_error(c, 403, "%s", "403 Forbidden: this rbcx session needs the token it printed at start (?token=...)\n");
    return 403;
  }
  if (uri == "/ws") return 0;  // on to the WebSocket handlers
  if (uri == "/" || uri == "/index.html") {
    send_ok(c, "text/html; charset=utf-8", opt_.page);
    return 200;
  }
  if (uri == "/status") {
    send_ok(c, "application/json", status_());
    return 200;
  }
  mg_send_http_error(c, 404, "%s", "404: this server has /, /status and /ws\n");
  return 404;
}

void Server::on_ready(mg_connection* c) {
  auto cl = std::make_shared<Client>();
  cl->conn = c;
  mg_set_user_connection_data(c, cl.get());
  // Its sender starts with the current picture (sent_seq < seq_), without waiting for a new one.
  cl->sender = std::thread([this, raw = cl.get()] { send_loop(*raw); });
  {
    std::lock_guard<std::mutex> g(clients_mutex_);
    clients_.push_back(cl);
  }
  std::fprintf(stderr, "serve: a viewer connected from %s (%d watching)\n", mg_get_request_info(c)->remote_addr, clients());
}

int Server::on_data(mg_connection* c, int bits, const char* data, std::size_t len) {
  auto* cl = static_cast<Client*>(mg_get_user_connection_data(c));
  const int opcode = bits & 0x0f;
  if (opcode == MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE) return 0;
  if (opcode == MG_WEBSOCKET_OPCODE_PING || opcode == MG_WEBSOCKET_OPCODE_PONG) return 1;
  std::string why = "not a text message";
  std::optional<InputEvent> e;
  if (opcode == MG_WEBSOCKET_OPCODE_TEXT && (bits & 0x80))
    e = parse_message(std::string_view(data, len), opt_.frame_width, opt_.frame_height, &why);
  if (e) {
    {
      std::lock_guard<std::mutex> g(events_mutex_);
      events_.push_back(std::move(*e));
    }
    events_cv_.notify_all();
    return 1;
  }
  ++bad_messages_;
  const int bad = cl ? ++cl->bad : bad_message_limit;
  std::fprintf(stderr, "serve: dropped a message \"%s\": %s%s\n", quoted(data, len).c_str(), why.c_str(),
               bad >= bad_message_limit ? "; closing that connection after repeated bad messages" : "");
  return bad >= bad_message_limit ? 0 : 1;
}

// civetweb frees the connection when this returns: its sender has ended by then.
void Server::on_close(const mg_connection* c) {
  std::shared_ptr<Client> gone;
  {
    std::lock_guard<std::mutex> g(clients_mutex_);
    const auto it = std::find_if(clients_.begin(), clients_.end(), [&](const auto& cl) { return cl->conn == c; });
    if (it == clients_.end()) return;  // the server is stopping and has stopped it already
    gone = *it;
    clients_.erase(it);
  }
  stop_sender(*gone);
}

void Server::stop_sender(Client& cl) {
  {
    std::lock_guard<std::mutex> g(frame_mutex_);
    cl.closing = true;
  }
  frame_cv_.notify_all();
  if (cl.sender.joinable()) cl.sender.join();
}

int Server::clients() const {
  std::lock_guard<std::mutex> g(clients_mutex_);
  return static_cast<int>(clients_.size());
}

void Server::publish(std::shared_ptr<const std::vector<std::uint8_t>> jpeg) {
  {
    std::lock_guard<std::mutex> g(frame_mutex_);
    latest_ = std::move(jpeg);
    ++seq_;
  }
  frame_cv_.notify_all();
}

std::vector<InputEvent> Server::take_events(int timeout_ms) {
  std::unique_lock<std::mutex> l(events_mutex_);
  events_cv_.wait_for(l, std::chrono::milliseconds(timeout_ms), [&] { return !events_.empty() || woken_; });
  woken_ = false;
  std::vector<InputEvent> out;
  out.swap(events_);
  return out;
}

void Server::wake() {
  {
    std::lock_guard<std::mutex> g(events_mutex_);
    woken_ = true;
  }
  events_cv_.notify_all();
}

// Sends one client the newest frame it has not had, whenever there is one. Only this thread
// writes to the connection, and stop_sender waits for it before the connection goes.
void Server::send_loop(Client& cl) {
  for (;;) {
    std::shared_ptr<const std::vector<std::uint8_t>> frame;
    {
      std::unique_lock<std::mutex> l(frame_mutex_);
      frame_cv_.wait(l, [&] { return stopping_ || cl.closing || (latest_ && seq_ > cl.sent_seq); });
      if (stopping_ || cl.closing) return;
      frame = latest_;
      cl.sent_seq = seq_;
    }
    const int n = mg_websocket_write(cl.conn, MG_WEBSOCKET_OPCODE_BINARY, reinterpret_cast<const char*>(frame->data()),
                                     frame->size());
    if (n > 0) {
      ++frames_sent_;
      bytes_sent_ += static_cast<long>(frame->size());
    }
  }
}

}  // namespace rbcx::serve
