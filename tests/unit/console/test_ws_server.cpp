// The console's server over loopback, driven by Boost.Beast clients: the Foxglove greeting,
// subscriptions and messageData, and every kind of bad input refused without stopping it.
#include <utility>

#include <boost/asio.hpp>
#include <boost/beast.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "foxglove_protocol.hpp"
#include "ws_server.hpp"

namespace despin::console {
namespace {
namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;
using nlohmann::json;

class Server : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("despin-ws-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "index.html") << "<html>despin</html>";
    ServerOptions o;
    o.port = 0;
    o.mounts = {{"/", dir_}};
    o.max_queue_bytes_per_client = 1u << 20;
    ServerHooks hooks{[] {
                        return std::vector<std::string>{server_info_json("despin-console", "1"),
                                                        advertise_json({{1, "despin_A", "cdr", "despin::A", "x", "omgidl"}})};
                      },
                      [](std::uint32_t id) { return id == 1; },
                      [this](std::string_view auth, std::string_view body) {
                        commands_.emplace_back(auth, body);
                        return HttpReply{auth == "Bearer t" ? 200 : 401, R"({"accepted":true})"};
                      },
                      {},
                      {},
                      [this] {
                        ++status_asked_;
                        return HttpReply{200, R"({"state":"none"})"};
                      }};
    server_ = std::make_unique<WsServer>(o, std::move(hooks));
  }
  void TearDown() override {
    server_.reset();
    std::filesystem::remove_all(dir_);
  }

  // A connected WebSocket client that offered `protocol`.
  std::unique_ptr<websocket::stream<tcp::socket>> connect(const std::string& protocol = std::string(kSubprotocol)) {
    auto ws = std::make_unique<websocket::stream<tcp::socket>>(ioc_);
    ws->next_layer().connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), server_->port()));
    ws->set_option(websocket::stream_base::decorator(
        [protocol](websocket::request_type& r) { r.set(http::field::sec_websocket_protocol, protocol); }));
    ws->handshake("127.0.0.1", "/");
    return ws;
  }
  static json read_json(websocket::stream<tcp::socket>& ws) {
    beast::flat_buffer b;
    ws.read(b);
    EXPECT_TRUE(ws.got_text());
    return json::parse(beast::buffers_to_string(b.data()));
  }
  // One raw HTTP exchange: the status of the response to `request`.
  int http_status(const std::string& request, std::string* body = nullptr) {
    tcp::socket s(ioc_);
    s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), server_->port()));
    beast::error_code wec;  // a refused request may be cut off by the server: read its answer anyway
    net::write(s, net::buffer(request), wec);
    beast::flat_buffer b;
    http::response<http::string_body> res;
    beast::error_code ec;
    http::read(s, b, res, ec);
    if (ec) return -1;
    if (body) *body = res.body();
    return static_cast<int>(res.result_int());
  }

  net::io_context ioc_;
  std::filesystem::path dir_;
  std::vector<std::pair<std::string, std::string>> commands_;  // (authorization, body) the hook got
  int status_asked_ = 0;                                        // GET /api/run answered by the hook
  std::unique_ptr<WsServer> server_;
};

TEST_F(Server, GreetsSubscribesAndForwardsPayloadsUnchanged) {
  auto ws = connect();
  EXPECT_EQ(read_json(*ws)["op"], "serverInfo");
  const json adv = read_json(*ws);
  EXPECT_EQ(adv["op"], "advertise");
  EXPECT_EQ(adv["channels"][0]["schemaEncoding"], "omgidl");
  ws->text(true);
  ws->write(net::buffer(std::string(R"({"op":"subscribe","subscriptions":[{"id":5,"channelId":1}]})")));
  const std::vector<std::uint8_t> payload{0, 1, 0, 0, 42, 43, 44, 0};
  for (int i = 0; i < 50 && server_->stats().frames_sent == 0; ++i) {  // the subscription lands on the I/O thread
    server_->publish(1, 123, std::make_shared<const std::vector<std::uint8_t>>(payload));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  beast::flat_buffer b;
  ws->read(b);
  ASSERT_TRUE(ws->got_binary());
  const std::string f = beast::buffers_to_string(b.data());
  EXPECT_EQ(std::vector<std::uint8_t>(f.begin(), f.end()), message_data_frame(5, 123, payload));
  server_->unadvertise(1);
  json u;
  while (true) {  // skip the frames of the other publish() calls, queued before the unadvertise
    beast::flat_buffer next;
    ws->read(next);
    if (ws->got_text()) {
      u = json::parse(beast::buffers_to_string(next.data()));
      break;
    }
  }
  EXPECT_EQ(u["op"], "unadvertise");
}

TEST_F(Server, ALateSubscriberFirstGetsTheHistoryThenLiveSamples) {
  for (std::uint8_t i = 0; i < 3; ++i)
    server_->publish(1, 100 + i, std::make_shared<const std::vector<std::uint8_t>>(4, i));
  for (int i = 0; i < 100 && server_->history().count(1) < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  auto ws = connect();
  read_json(*ws);
  read_json(*ws);
  ws->text(true);
  ws->write(net::buffer(std::string(R"({"op":"subscribe","subscriptions":[{"id":9,"channelId":1}]})")));
  for (std::uint8_t i = 0; i < 3; ++i) {
    beast::flat_buffer b;
    ws->read(b);
    const std::string f = beast::buffers_to_string(b.data());
    EXPECT_EQ(std::vector<std::uint8_t>(f.begin(), f.end()), message_data_frame(9, 100 + i, std::vector<std::uint8_t>(4, i)));
  }
  server_->publish(1, 200, std::make_shared<const std::vector<std::uint8_t>>(4, 7));
  beast::flat_buffer b;
  ws->read(b);
  const std::string f = beast::buffers_to_string(b.data());
  EXPECT_EQ(std::vector<std::uint8_t>(f.begin(), f.end()), message_data_frame(9, 200, std::vector<std::uint8_t>(4, 7)));
}

TEST_F(Server, UnknownSubscriptionIdGetsAnErrorStatus) {
  auto ws = connect();
  read_json(*ws);
  read_json(*ws);
  ws->text(true);
  ws->write(net::buffer(std::string(R"({"op":"unsubscribe","subscriptionIds":[77]})")));
  const json st = read_json(*ws);
  EXPECT_EQ(st["op"], "status");
  EXPECT_EQ(st["level"], 2);
  EXPECT_NE(st["message"].get<std::string>().find("77"), std::string::npos);
}

TEST_F(Server, AMalformedFrameClosesOnlyThatClient) {
  auto bad = connect();
  read_json(*bad);
  read_json(*bad);
  // An unmasked frame with a reserved opcode: a protocol violation from a client.
  net::write(bad->next_layer(), net::buffer(std::string("\x83\x05hello", 7)));
  beast::flat_buffer b;
  beast::error_code ec;
  bad->read(b, ec);
  EXPECT_TRUE(ec);
  auto good = connect();
  EXPECT_EQ(read_json(*good)["op"], "serverInfo");
}

TEST_F(Server, RefusesBadHttpWithAClearStatus) {
  std::string body;
  EXPECT_EQ(http_status("GET / HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n", &body), 200);
  EXPECT_EQ(body, "<html>despin</html>");
  EXPECT_EQ(http_status("GET /../../etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n"), 404);
  EXPECT_EQ(http_status("DELETE / HTTP/1.1\r\nHost: x\r\n\r\n"), 405);
  EXPECT_EQ(http_status("GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(20000, 'a') + "\r\n\r\n"), 431);
  EXPECT_EQ(http_status("POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 100000\r\n\r\n" + std::string(100000, 'b')), 413);
  EXPECT_EQ(http_status("this is not http\r\n\r\n"), 400);
  EXPECT_EQ(http_status("GET / HTTP/1.1\r\nHost: x\r\nConnection: Upgrade\r\nUpgrade: websocket\r\nSec-WebSocket-Version: 13\r\n"
                        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Protocol: chat\r\n\r\n", &body),
            400);
  EXPECT_NE(body.find("foxglove.websocket.v1"), std::string::npos);
  auto ws = connect();  // still serving
  EXPECT_EQ(read_json(*ws)["op"], "serverInfo");
}

TEST_F(Server, CommandsArePostedWithTheirAuthorizationToTheHook) {
  std::string body;
  EXPECT_EQ(http_status("POST /api/command HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer t\r\nContent-Length: 2\r\n"
                        "Connection: close\r\n\r\n{}", &body), 200);
  EXPECT_EQ(body, "{\"accepted\":true}\n");
  EXPECT_EQ(http_status("POST /api/command HTTP/1.1\r\nHost: x\r\nContent-Length: 2\r\nConnection: close\r\n\r\n{}"), 401);
  EXPECT_EQ(http_status("GET /api/command HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer t\r\n\r\n"), 405);
  ASSERT_EQ(commands_.size(), 2u);  // the GET never reached it
  EXPECT_EQ(commands_[0], (std::pair<std::string, std::string>{"Bearer t", "{}"}));
  EXPECT_EQ(commands_[1], (std::pair<std::string, std::string>{"", "{}"}));
}

TEST_F(Server, TheRunStatusIsAGetWithoutTokenAndOtherMethodsAreRefused) {
  std::string body;
  EXPECT_EQ(http_status("GET /api/run HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n", &body), 200);
  EXPECT_EQ(body, "{\"state\":\"none\"}\n");
  EXPECT_EQ(http_status("GET /api/run?x=1 HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n"), 200);
  EXPECT_EQ(http_status("POST /api/run HTTP/1.1\r\nHost: x\r\nContent-Length: 2\r\nConnection: close\r\n\r\n{}"), 405);
  EXPECT_EQ(status_asked_, 2);  // the POST never reached it
  EXPECT_TRUE(commands_.empty());
}

TEST_F(Server, ASlowClientsQueueIsBoundedAndDropsAreCounted) {
  auto ws = connect();
  read_json(*ws);
  read_json(*ws);
  ws->text(true);
  ws->write(net::buffer(std::string(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})")));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  auto big = std::make_shared<const std::vector<std::uint8_t>>(64 * 1024, 7);
  for (int i = 0; i < 400; ++i) server_->publish(1, i, big);  // 25 MB to a client that reads nothing
  for (int i = 0; i < 100 && server_->stats().dropped == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_GT(server_->stats().dropped, 0u);
  EXPECT_LE(server_->stats().frames_sent + server_->stats().dropped, 400u);
}

}  // namespace
}  // namespace despin::console
