// An F Prime-style tester for a despin service: the service runs in this process on a thread
// of its own (its own participant, shell and adapter, exactly as run_service<> builds them);
// the tester holds the other ends of its ports — a writer for each input, readers for each
// output — on a second participant of a private loopback domain, and drives the run with
// RunControl. No second process, no supervisor.
#pragma once

#include <chrono>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "kit/service_shell.hpp"
#include "kit/stop_signals.hpp"

namespace despin::services::testing {

// `domain` is the test's id in the tree; the build's DESPIN_TEST_DOMAIN_OFFSET shifts it as it
// shifts the integration tests' ids, so two checkouts testing at once never share a domain.
inline int tester_domain(int domain) { return domain + DESPIN_TEST_DOMAIN_OFFSET; }

inline dds::ParticipantOptions tester_participant(int domain, const std::string& name) {
  dds::ParticipantOptions p;
  p.profile_file = DESPIN_SOURCE_DIR "/deploy/dds/fastdds-loopback.xml";
  p.domain_id = tester_domain(domain);
  p.name = name;
  return p;
}

template <class Service>
class ServiceTester {
 public:
  // The service loads `scenario_path` itself (--scenario, with `sets` as --set) and expects
  // no observers.
  ServiceTester(std::string scenario_path, int domain, typename Service::Options own = {},
                std::vector<std::string> sets = {})
      : domain_(domain), own_(std::move(own)), peer_(tester_participant(domain, "tester")), status_in_(peer_),
        control_out_(peer_) {
    options_.scenario_path = std::move(scenario_path);
    options_.sets = std::move(sets);
    options_.domain_id = tester_domain(domain);
    options_.dds_profile = DESPIN_SOURCE_DIR "/deploy/dds/fastdds-loopback.xml";
    options_.observers = {"none"};
    options_.extra_writers = {"tester"};  // the tester's participant plays every peer
    options_.discovery_timeout_s = 20;
  }
  ~ServiceTester() {
    if (thread_.joinable()) stop();
  }

  // The tester's end of an input port (created on first use; create before start()).
  template <class T>
  dds::Writer<T>& input() {
    auto& slot = writers_[std::string(dds::TopicTraits<T>::type)];
    if (!slot) {
      auto w = std::make_shared<dds::Writer<T>>(peer_);
      matched_.push_back([w](std::chrono::nanoseconds t) { return w->wait_for_readers(1, t); });
      slot = w;
    }
    return *std::static_pointer_cast<dds::Writer<T>>(slot);
  }
  // The tester's end of an output port; `index` > 0 gives further readers of the same topic
  // (a service that waits for several readers of one topic).
  template <class T>
  dds::Reader<T>& output(int index = 0) {
    auto& slot = readers_[std::string(dds::TopicTraits<T>::type) + "#" + std::to_string(index)];
    if (!slot) {
      auto r = std::make_shared<dds::Reader<T>>(peer_);
      matched_.push_back([r](std::chrono::nanoseconds t) { return r->wait_for_writers(1, t); });
      slot = r;
    }
    return *std::static_pointer_cast<dds::Reader<T>>(slot);
  }

  // Starts the service's thread, waits for its READY heartbeat and for every port of the
  // tester to match the service's end (the service's READY says it sees the tester's
  // endpoints, not that the tester's writers see its readers: a sample written before that
  // match is lost), then sends RunControl START.
  void start() {
    auto ready = constructed_.get_future();
    thread_ = std::thread([this] {
      try {
        dds::Participant participant(tester_participant(domain_, Service::kName));
        ServiceShell shell(participant, Service::kName, options_, wakeup_);
        const auto scn = shell.obtain_scenario();
        Service service(participant, shell, scn, own_);
        constructed_.set_value();
        exit_code_ = service.run();
      } catch (...) {
        error_ = std::current_exception();
        try {
          constructed_.set_value();
        } catch (...) {  // already set: the service failed while running
        }
      }
    });
    ready.wait();
    if (error_) std::rethrow_exception(error_);
    wait_for_state(despin::SERVICE_READY, std::chrono::seconds(30));
    for (const auto& matched : matched_)
      if (!matched(std::chrono::seconds(30)))
        throw std::runtime_error(std::string(Service::kName) + ": a tester port never matched the service");
    command(despin::RUN_START);
  }

  void command(despin::RunCommand c) {
    despin::RunControl rc;
    rc.seq(++command_seq_);
    rc.target_id(target_id_);
    rc.command(c);
    control_out_.write(rc);
  }

  // The newest heartbeat of the service in the given state within `timeout` (throws if none).
  despin::ServiceStatus wait_for_state(despin::ServiceState state, std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (error_) std::rethrow_exception(error_);
      if (auto s = status_in_.take(std::chrono::milliseconds(50))) {
        if (s->service_name() != Service::kName) continue;
        target_id_ = s->target_id();
        if (s->state() == state) return *s;
      }
    }
    throw std::runtime_error(std::string(Service::kName) + " did not reach state " + std::to_string(state));
  }

  // RunControl STOP; joins the thread; the service's exit code (rethrows its exception).
  int stop() {
    command(despin::RUN_STOP);
    if (thread_.joinable()) thread_.join();
    if (error_) std::rethrow_exception(error_);
    return exit_code_;
  }

 private:
  int domain_;
  ServiceOptions options_;
  typename Service::Options own_;
  Wakeup wakeup_;
  dds::Participant peer_;
  dds::Reader<despin::ServiceStatus> status_in_;
  dds::Writer<despin::RunControl> control_out_;
  std::map<std::string, std::shared_ptr<void>> writers_, readers_;
  std::vector<std::function<bool(std::chrono::nanoseconds)>> matched_;
  std::promise<void> constructed_;
  std::thread thread_;
  std::exception_ptr error_;
  int exit_code_ = -1;
  uint64_t command_seq_ = 0;
  std::string target_id_;
};

}  // namespace despin::services::testing
