#include "ws_server.hpp"

#include <utility>  // before asio: Boost 1.74 asio uses std::exchange without including it

#include <boost/asio.hpp>
#include <boost/beast.hpp>

#include <array>
#include <deque>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "foxglove_protocol.hpp"

namespace despin::console {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

class WsSession;

struct WsServer::Impl : std::enable_shared_from_this<WsServer::Impl> {
  ServerOptions opt;
  ServerHooks hooks;
  std::unique_ptr<History> history;
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  std::set<std::shared_ptr<WsSession>> sessions;  // I/O thread only
  std::thread io;
  std::atomic<std::uint64_t> frames_sent{0}, dropped{0}, http_requests{0}, clients{0};
  std::once_flag stopped;

  void accept();
};

// One WebSocket client: its subscriptions and its send queue (I/O thread only).
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket socket, WsServer::Impl& server) : ws_(std::move(socket)), server_(server) {}

  void start(http::request<http::string_body> req) {
    ws_.read_message_max(server_.opt.max_ws_message_bytes);
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
      res.set(http::field::sec_websocket_protocol, std::string(kSubprotocol));
      res.set(http::field::server, "despin-console");
    }));
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->server_.sessions.insert(self);
      ++self->server_.clients;
      if (self->server_.hooks.greeting)
        for (auto& t : self->server_.hooks.greeting()) self->send_text(std::move(t));
      self->read();
    });
  }

  void send_text(std::string text) {
    auto s = std::make_shared<const std::string>(std::move(text));
    queue_.push_back({false, s, nullptr});
    queued_ += s->size();
    write_next();
  }

  void send_sample(std::uint32_t channel, std::uint64_t log_ns, const std::vector<std::uint8_t>& payload) {
    const std::int64_t sub = subs_.subscription_of(channel);
    if (sub >= 0) send_frame(static_cast<std::uint32_t>(sub), log_ns, payload);
  }

  void send_frame(std::uint32_t sub, std::uint64_t log_ns, const std::vector<std::uint8_t>& payload) {
    if (queued_ + payload.size() + 13 > server_.opt.max_queue_bytes_per_client) {
      ++server_.dropped;
      return;
    }
    auto f = std::make_shared<const std::vector<std::uint8_t>>(message_data_frame(sub, log_ns, payload));
    queued_ += f->size();
    queue_.push_back({true, nullptr, f});
    write_next();
  }

  void drop_channel(std::uint32_t channel) { subs_.drop_channel(channel); }

  void close() {
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().close(ec);
  }

  // Sends what is queued, then a close frame (going away): a stopping console still
  // delivers every frame it accepted.
  void finish() {
    finishing_ = true;
    if (!writing_ && queue_.empty()) close_gracefully();
  }

 private:
  struct Out {
    bool binary;
    std::shared_ptr<const std::string> text;
    std::shared_ptr<const std::vector<std::uint8_t>> bytes;
    std::size_t size() const { return binary ? bytes->size() : text->size(); }
  };

  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->gone();  // closed, or a malformed/oversized frame: drop this client only
      if (!self->ws_.got_text()) {
        self->send_text(status_json(StatusLevel::Error, "binary client messages are not supported (no clientPublish)"));
      } else {
        const std::string text = beast::buffers_to_string(self->in_.data());
        if (self->server_.hooks.client_text)
          if (auto replies = self->server_.hooks.client_text(text)) {
            for (auto& r : *replies) self->send_text(std::move(r));
            self->in_.consume(self->in_.size());
            return self->read();
          }
        std::vector<std::pair<std::uint32_t, std::uint32_t>> added;
        for (auto& p : self->subs_.apply(text, self->server_.hooks.advertised, &added))
          self->send_text(status_json(StatusLevel::Error, p));
        for (const auto& [sub, channel] : added)  // what it missed, then live (same thread: no gap, no repeat)
          for (const auto& h : self->server_.history->samples(channel)) self->send_frame(sub, h.log_time_ns, *h.payload);
      }
      self->in_.consume(self->in_.size());
      self->read();
    });
  }

  void close_gracefully() {
    ws_.async_close(websocket::close_code::going_away, [self = shared_from_this()](beast::error_code) { self->gone(); });
  }

  void write_next() {
    if (writing_) return;
    if (queue_.empty()) {
      if (finishing_) close_gracefully();
      return;
    }
    writing_ = true;
    const Out& o = queue_.front();
    ws_.binary(o.binary);
    auto done = [self = shared_from_this()](beast::error_code ec, std::size_t) {
      const Out& sent = self->queue_.front();
      self->queued_ -= sent.size();
      if (sent.binary) ++self->server_.frames_sent;
      self->queue_.pop_front();
      self->writing_ = false;
      if (ec) return self->gone();
      self->write_next();
    };
    if (o.binary)
      ws_.async_write(net::buffer(*o.bytes), std::move(done));
    else
      ws_.async_write(net::buffer(*o.text), std::move(done));
  }

  void gone() {
    if (server_.sessions.erase(shared_from_this())) --server_.clients;
  }

  websocket::stream<beast::tcp_stream> ws_;
  WsServer::Impl& server_;
  beast::flat_buffer in_;
  Subscriptions subs_;
  std::deque<Out> queue_;
  std::size_t queued_ = 0;
  bool writing_ = false;
  bool finishing_ = false;
};

// One plain HTTP connection: reads a request with size limits, then serves a file or hands
// the socket to a WebSocket session.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, WsServer::Impl& server) : stream_(std::move(socket)), server_(server) {}

  void read() {
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(server_.opt.max_request_header_bytes));
    parser_->body_limit(server_.opt.max_request_body_bytes);
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec == http::error::header_limit) return self->refuse(http::status::request_header_fields_too_large, "request header too large");
      if (ec == http::error::body_limit) return self->refuse(http::status::payload_too_large, "request body too large");
      if (ec == http::error::end_of_stream || ec == beast::error::timeout) return self->shutdown();
      if (ec) return self->refuse(http::status::bad_request, "malformed HTTP request");
      self->handle(self->parser_->release());
    });
  }

 private:
  void handle(http::request<http::string_body> req) {
    if (websocket::is_upgrade(req)) {
      const std::string offered(req[http::field::sec_websocket_protocol]);
      bool ok = false;
      std::istringstream list(offered);
      for (std::string p; std::getline(list, p, ',');) {
        p.erase(0, p.find_first_not_of(' '));
        p.erase(p.find_last_not_of(' ') + 1);
        ok |= p == kSubprotocol;
      }
      if (!ok) return refuse(http::status::bad_request, "WebSocket subprotocol foxglove.websocket.v1 required");
      stream_.expires_never();
      std::make_shared<WsSession>(stream_.release_socket(), server_)->start(std::move(req));
      return;
    }
    ++server_.http_requests;
    const std::string_view target(req.target().data(), req.target().size());
    const std::string_view api = target.substr(0, target.find('?'));
    const auto* hook = api == "/api/command" ? &server_.hooks.command
                       : api == "/api/alarm/acknowledge" ? &server_.hooks.acknowledge : nullptr;
    const bool status = api == "/api/run" && server_.hooks.run_status;
    if ((hook && *hook) || status) {
      if (status && req.method() != http::verb::get) return refuse(http::status::method_not_allowed, "GET only");
      if (!status && req.method() != http::verb::post) return refuse(http::status::method_not_allowed, "POST only");
      const auto auth = req[http::field::authorization];
      const HttpReply r = status ? server_.hooks.run_status() : (*hook)(std::string_view(auth.data(), auth.size()), req.body());
      auto res = std::make_shared<http::response<http::string_body>>(static_cast<http::status>(r.status), req.version());
      res->set(http::field::server, "despin-console");
      res->set(http::field::content_type, "application/json");
      res->set(http::field::cache_control, "no-store");
      if (r.status == 401) res->set(http::field::www_authenticate, "Bearer realm=\"despin-console\"");
      res->keep_alive(req.keep_alive());
      res->body() = r.json_body + "\n";
      res->prepare_payload();
      return send(res, !req.keep_alive());
    }
    if (req.method() != http::verb::get && req.method() != http::verb::head)
      return refuse(http::status::method_not_allowed, "only GET and HEAD");
    const auto file = resolve_target(server_.opt.mounts, std::string_view(req.target().data(), req.target().size()));
    if (!file) return refuse(http::status::not_found, "not found");
    std::ifstream in(*file, std::ios::binary);
    std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto res = std::make_shared<http::response<http::string_body>>(http::status::ok, req.version());
    res->set(http::field::server, "despin-console");
    res->set(http::field::content_type, std::string(content_type(*file)));
    res->set(http::field::cache_control, "no-cache");
    res->keep_alive(req.keep_alive());
    if (req.method() == http::verb::get) res->body() = std::move(body);
    res->prepare_payload();
    if (req.method() == http::verb::head) res->content_length(body.size());
    send(res, !req.keep_alive());
  }

  void refuse(http::status status, const std::string& why) {
    auto res = std::make_shared<http::response<http::string_body>>(status, 11);
    res->set(http::field::server, "despin-console");
    res->set(http::field::content_type, "text/plain; charset=utf-8");
    res->body() = why + "\n";
    res->keep_alive(false);
    res->prepare_payload();
    send(res, true);
  }

  void send(std::shared_ptr<http::response<http::string_body>> res, bool close) {
    http::async_write(stream_, *res, [self = shared_from_this(), res, close](beast::error_code ec, std::size_t) {
      if (ec || close) return self->shutdown();
      self->read();
    });
  }

  // Lingering close (RFC 9112 §9.6): a request refused before it was read whole (431, 413)
  // leaves the client still sending; closing at once would answer that with a reset, which
  // can throw our response away on the client's side. So after the response the sending side
  // is shut and what still arrives is read and discarded, until the client closes, 2 s pass
  // or 1 MiB has been thrown away.
  void shutdown() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.expires_after(std::chrono::seconds(2));
    drain();
  }

  void drain() {
    stream_.async_read_some(net::buffer(sink_), [self = shared_from_this()](beast::error_code ec, std::size_t n) {
      self->drained_bytes_ += n;
      if (!ec && self->drained_bytes_ < (1u << 20)) self->drain();
    });
  }

  beast::tcp_stream stream_;
  WsServer::Impl& server_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::array<char, 4096> sink_{};
  std::size_t drained_bytes_ = 0;
};

void WsServer::Impl::accept() {
  acceptor.async_accept(net::make_strand(ioc), [self = shared_from_this()](beast::error_code ec, tcp::socket s) {
    if (ec == net::error::operation_aborted) return;
    if (!ec) std::make_shared<HttpSession>(std::move(s), *self)->read();
    self->accept();
  });
}

WsServer::WsServer(ServerOptions options, ServerHooks hooks) : impl_(std::make_shared<Impl>()) {
  impl_->opt = std::move(options);
  impl_->hooks = std::move(hooks);
  impl_->history = std::make_unique<History>(impl_->opt.history_age, impl_->opt.history_max_bytes);
  const std::string where = impl_->opt.address + ":" + std::to_string(impl_->opt.port);
  try {
    const tcp::endpoint ep(net::ip::make_address(impl_->opt.address), impl_->opt.port);
    impl_->acceptor.open(ep.protocol());
    impl_->acceptor.set_option(net::socket_base::reuse_address(true));
    impl_->acceptor.bind(ep);
    impl_->acceptor.listen(net::socket_base::max_listen_connections);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot listen on " + where + ": " + e.what());
  }
  impl_->accept();
  impl_->io = std::thread([impl = impl_] { impl->ioc.run(); });
}

WsServer::~WsServer() { stop(); }

void WsServer::stop() {
  std::call_once(impl_->stopped, [this] {
    net::post(impl_->ioc, [impl = impl_] {
      beast::error_code ec;
      impl->acceptor.close(ec);
      for (auto& s : impl->sessions) s->finish();
    });
    // Up to 2 s for the clients to take what is queued for them.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (impl_->clients.load() > 0 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    net::post(impl_->ioc, [impl = impl_] {
      for (auto& s : impl->sessions) s->close();
      impl->sessions.clear();
      impl->ioc.stop();
    });
    if (impl_->io.joinable()) impl_->io.join();
  });
}

std::uint16_t WsServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void WsServer::publish(std::uint32_t channel, std::uint64_t log_ns, std::shared_ptr<const std::vector<std::uint8_t>> payload) {
  net::post(impl_->ioc, [impl = impl_, channel, log_ns, payload = std::move(payload)] {
    impl->history->add(channel, {log_ns, payload});
    for (auto& s : impl->sessions) s->send_sample(channel, log_ns, *payload);
  });
}

void WsServer::publish(std::vector<OutgoingSample> batch) {
  if (batch.empty()) return;
  net::post(impl_->ioc, [impl = impl_, batch = std::move(batch)] {
    for (const OutgoingSample& o : batch) {
      impl->history->add(o.channel_id, {o.log_time_ns, o.payload});
      for (auto& s : impl->sessions) s->send_sample(o.channel_id, o.log_time_ns, *o.payload);
    }
  });
}

void WsServer::send_text_all(std::string text) {
  net::post(impl_->ioc, [impl = impl_, text = std::move(text)] {
    for (auto& s : impl->sessions) s->send_text(text);
  });
}

void WsServer::clear_history() {
  net::post(impl_->ioc, [impl = impl_] { impl->history->clear_unlatched(); });
}

void WsServer::unadvertise(std::uint32_t channel) {
  net::post(impl_->ioc, [impl = impl_, channel] {
    for (auto& s : impl->sessions) {
      s->drop_channel(channel);
      s->send_text(unadvertise_json({channel}));
    }
  });
}

History& WsServer::history() { return *impl_->history; }

ServerStats WsServer::stats() const {
  return {impl_->clients.load(), impl_->frames_sent.load(), impl_->dropped.load(), impl_->http_requests.load()};
}

}  // namespace despin::console
