// despin-console's network side: one TCP port serving HTTP (the operator page's static files,
// http_files.hpp) and WebSocket upgrades speaking foxglove.websocket.v1 (foxglove_protocol.hpp).
// Boost.Beast carries HTTP and the WebSocket framing; one I/O thread runs every session.
//
// Thread safety: publish(), send_text_all() and unadvertise() may be called from any thread
// (they post to the I/O thread). Each client has a bounded send queue: a frame that would
// exceed it is dropped and counted (stats().dropped), never blocking the DDS side.
// Refused with a status and a closed connection, the console going on: an HTTP request
// over the size limits (431/413), a method other than GET/HEAD (405), a path outside the
// page (404), a WebSocket upgrade without the subprotocol (400), a malformed or oversized
// WebSocket frame (the connection is closed). POST /api/command goes to ServerHooks::command,
// POST /api/alarm/acknowledge to ServerHooks::acknowledge (401 carries WWW-Authenticate:
// Bearer); any other method there is 405.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "history.hpp"
#include "http_files.hpp"

namespace despin::console {

struct ServerOptions {
  std::string address = "127.0.0.1";
  std::uint16_t port = 8765;                         // 0: any free port (see WsServer::port())
  std::vector<Mount> mounts;                         // the page's folders
  std::size_t max_queue_bytes_per_client = 64u << 20;
  std::size_t max_request_header_bytes = 8 * 1024;
  std::size_t max_request_body_bytes = 16 * 1024;
  std::size_t max_ws_message_bytes = 64 * 1024;
  std::chrono::seconds history_age{600};             // ring buffer: a late subscriber gets this much
  std::size_t history_max_bytes = 256u << 20;        // ... within this many bytes over all channels
};

// The answer to a POST /api/command (the operator's commands, console.cpp).
struct HttpReply {
  int status = 200;           // 200, 400, 401, 409, 503
  std::string json_body;      // application/json
};

struct ServerHooks {
  // The text messages a new WebSocket client gets first (serverInfo, advertise), on the I/O thread.
  std::function<std::vector<std::string>()> greeting;
  // Whether a channel id is on offer now, for subscribe requests (I/O thread).
  std::function<bool(std::uint32_t)> advertised;
  // POST /api/command: the Authorization header's value and the body (I/O thread). Unset:
  // the path is 404.
  std::function<HttpReply(std::string_view authorization, std::string_view body)> command;
  // POST /api/alarm/acknowledge: the same (alarm_watch.hpp). Unset: the path is 404.
  std::function<HttpReply(std::string_view authorization, std::string_view body)> acknowledge;
  // A client's text message before the subscriptions see it (I/O thread): the texts to send
  // back when the hook took it (playback parameters, playback_parameters.hpp), else nullopt.
  std::function<std::optional<std::vector<std::string>>(std::string_view text)> client_text;
  // GET /api/run: where the run is (run_status_json, operator_commands.hpp), no token needed:
  // the page's WebSocket shows the same to anyone who can reach the port. Unset: 404.
  std::function<HttpReply()> run_status;
};

// One sample for publish(batch): its channel, receive time and payload.
struct OutgoingSample {
  std::uint32_t channel_id;
  std::uint64_t log_time_ns;
  std::shared_ptr<const std::vector<std::uint8_t>> payload;
};

struct ServerStats {
  std::uint64_t clients = 0;        // WebSocket clients connected now
  std::uint64_t frames_sent = 0;    // messageData frames handed to sockets
  std::uint64_t dropped = 0;        // messageData frames dropped on a full client queue
  std::uint64_t http_requests = 0;  // plain HTTP requests answered (any status)
};

class WsServer {
 public:
  // Binds and listens (throws std::runtime_error naming address:port on failure) and starts
  // the I/O thread.
  WsServer(ServerOptions options, ServerHooks hooks);
  ~WsServer();
  WsServer(const WsServer&) = delete;
  WsServer& operator=(const WsServer&) = delete;

  std::uint16_t port() const;  // the bound port
  // One sample on a channel to every client subscribed to it, and into the history (a new
  // subscription first gets its channel's history, then the live samples).
  void publish(std::uint32_t channel_id, std::uint64_t log_time_ns, std::shared_ptr<const std::vector<std::uint8_t>> payload);
  // The same for many samples, in their order, handed to the I/O thread at once (one wake-up).
  void publish(std::vector<OutgoingSample> batch);
  // A text message (advertise, status...) to every client.
  void send_text_all(std::string text);
  // Drops the history of every channel but the latched ones, in order with the publish()es
  // before and after it (a seek of --mcap: a new subscriber gets what follows the seek).
  void clear_history();
  // Unadvertises a channel to every client and drops their subscriptions on it.
  void unadvertise(std::uint32_t channel_id);
  ServerStats stats() const;
  History& history();
  // Stops accepting, gives every client up to 2 s to take what is queued for it (then a
  // close frame, going away), and ends the I/O thread. Idempotent.
  void stop();

  struct Impl;  // ws_server.cpp

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace despin::console
