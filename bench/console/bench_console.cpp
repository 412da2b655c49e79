// despin-console's forwarding throughput to one WebSocket client, TwinState-size messages
// (208 bytes), against a raw loopback TCP stream of the same frames measured first in the
// same run (counter vs_raw = msgs/s over the baseline's msgs/s).
//   BM_RawTcp          baseline: the messageData frames written to a loopback socket and read
//   BM_ConsoleForward  WsServer::publish -> history + client queue -> Boost.Beast WebSocket ->
//                      a Beast client reading every frame; counter drops must stay 0
//                      (goal: >= 20 000 msgs/s)
#include <utility>

#include <benchmark/benchmark.h>
#include <boost/asio.hpp>
#include <boost/beast.hpp>

#include <sys/socket.h>
#include <sys/time.h>

#include <chrono>
#include <memory>
#include <thread>

#include "foxglove_protocol.hpp"
#include "ws_server.hpp"

namespace net = boost::asio;
namespace beast = boost::beast;
using tcp = net::ip::tcp;
using despin::console::message_data_frame;

namespace {
constexpr std::size_t kPayload = 208;
constexpr int kMessages = 50'000;
double g_raw_msgs_per_s = 0;

std::vector<std::uint8_t> payload() {
  std::vector<std::uint8_t> b(kPayload, 0x5a);
  b[0] = 0;
  b[1] = 1;
  return b;
}

void BM_RawTcp(benchmark::State& st) {
  const auto frame = message_data_frame(1, 0, payload());
  double msgs = 0, seconds = 0;
  for (auto _ : st) {
    net::io_context ioc;
    tcp::acceptor acc(ioc, tcp::endpoint(net::ip::make_address("127.0.0.1"), 0));
    tcp::socket reader(ioc), writer(ioc);
    writer.connect(acc.local_endpoint());
    acc.accept(reader);
    const auto t0 = std::chrono::steady_clock::now();
    std::thread w([&] {
      for (int i = 0; i < kMessages; ++i) net::write(writer, net::buffer(frame));
    });
    std::vector<std::uint8_t> in(frame.size());
    for (int i = 0; i < kMessages; ++i) net::read(reader, net::buffer(in));
    w.join();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    msgs += kMessages;
  }
  g_raw_msgs_per_s = msgs / seconds;
  st.counters["msgs_per_s"] = msgs / seconds;
}

void BM_ConsoleForward(benchmark::State& st) {
  double msgs = 0, seconds = 0, drops = 0;
  for (auto _ : st) {
    despin::console::ServerOptions o;
    o.port = 0;
    despin::console::WsServer server(
        o, {[] { return std::vector<std::string>{}; }, [](std::uint32_t id) { return id == 1; }});
    net::io_context ioc;
    beast::websocket::stream<tcp::socket> ws(ioc);
    ws.next_layer().connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), server.port()));
    ws.set_option(beast::websocket::stream_base::decorator([](beast::websocket::request_type& r) {
      r.set(beast::http::field::sec_websocket_protocol, "foxglove.websocket.v1");
    }));
    ws.handshake("127.0.0.1", "/");
    ws.text(true);
    ws.write(net::buffer(std::string(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})")));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the subscription lands on the I/O thread
    const auto p = payload();
    const auto t0 = std::chrono::steady_clock::now();
    std::thread w([&] {
      for (int i = 0; i < kMessages; ++i)
        server.publish(1, static_cast<std::uint64_t>(i), std::make_shared<const std::vector<std::uint8_t>>(p));
    });
    timeval two_s{2, 0};  // a dropped frame never arrives: stop reading after 2 s of silence
    setsockopt(ws.next_layer().native_handle(), SOL_SOCKET, SO_RCVTIMEO, &two_s, sizeof two_s);
    beast::flat_buffer b;
    int got = 0;
    beast::error_code ec;
    while (got < kMessages) {
      ws.read(b, ec);
      if (ec) break;
      b.consume(b.size());
      ++got;
    }
    w.join();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    msgs += got;
    drops += static_cast<double>(server.stats().dropped);
  }
  st.counters["msgs_per_s"] = msgs / seconds;
  st.counters["drops"] = drops;
  if (g_raw_msgs_per_s > 0) st.counters["vs_raw"] = (msgs / seconds) / g_raw_msgs_per_s;
}

}  // namespace

BENCHMARK(BM_RawTcp)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ConsoleForward)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
