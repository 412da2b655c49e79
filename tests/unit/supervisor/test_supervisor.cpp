// The supervisor's parts without DDS: the process group (real child processes: a clean one, a
// failing one, one that ignores SIGTERM) and the run figures from arrival times.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "child_process.hpp"
#include "process_group.hpp"
#include "run_report.hpp"

using namespace despin::services;

namespace {

// A folder of tiny service stand-ins (bash scripts).
std::string scripts_dir() {
  const std::string dir = ::testing::TempDir() + "/supervisor-scripts-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const auto script = [&](const std::string& name, const std::string& body) {
    const std::string p = dir + "/" + name;
    std::ofstream(p) << "#!/bin/bash\n" << body << "\n";
    ::chmod(p.c_str(), 0755);
  };
  script("svc-clean", "trap 'exit 0' TERM; while true; do sleep 0.05; done");
  script("svc-stubborn", "trap '' TERM; while true; do sleep 0.05; done");
  script("svc-fails", "exit 3");
  return dir;
}

}  // namespace

TEST(ProcessGroup, AMissingBinaryIsNamedBeforeAnythingStarts) {
  const std::string dir = scripts_dir();
  try {
    ProcessGroup g(dir, {"svc-clean", "svc-absent"});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "service binary svc-absent not found or not executable: " + dir +
                                         "/svc-absent (build it, or set --service-dir / DESPIN_SERVICE_DIR)");
  }
}

TEST(ProcessGroup, AChildThatEndsIsNamedWithItsPidAndStatusOnce) {
  ProcessGroup g(scripts_dir(), {"svc-clean", "svc-fails"});
  g.start({});
  std::vector<std::string> ended;
  for (int i = 0; i < 100 && ended.empty(); ++i) {
    ended = g.take_ended();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_NE(ended[0].find("svc-fails (pid "), std::string::npos) << ended[0];
  EXPECT_NE(ended[0].find(") exited with status 3"), std::string::npos) << ended[0];
  EXPECT_TRUE(g.take_ended().empty());  // reported once
  EXPECT_TRUE(g.stop(0.1, 2.0).empty());  // the clean one exits 0 on SIGTERM
  EXPECT_TRUE(g.empty());
}

TEST(ProcessGroup, AChildIgnoringSigtermIsKilledAndSaidSo) {
  ProcessGroup g(scripts_dir(), {"svc-clean", "svc-stubborn"});
  g.start({});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // both have installed their traps
  const auto t0 = std::chrono::steady_clock::now();
  const auto unclean = g.stop(0.1, 0.3);
  ASSERT_EQ(unclean.size(), 1u);
  EXPECT_EQ(unclean[0], "svc-stubborn ignored STOP and SIGTERM; killed");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(3));
}

// The supervisor's DDS sockets are opened without close-on-exec: a child must not inherit
// them (nor any other descriptor but stdin, stdout and stderr).
TEST(ChildProcess, InheritsOnlyStdinStdoutAndStderr) {
  const std::string out = (std::filesystem::temp_directory_path() / ("despin-fds-" + std::to_string(getpid()))).string();
  const int leak = open("/dev/null", O_RDONLY);  // no O_CLOEXEC, like an asio socket
  ASSERT_GE(leak, 3);
  {
    ChildProcess c("fds", "/bin/sh", {"-c", "ls /proc/$$/fd"}, out);
    ASSERT_TRUE(c.wait_exit(std::chrono::seconds(10)));
  }
  close(leak);
  std::ifstream f(out);
  std::vector<std::string> fds;
  for (std::string l; std::getline(f, l);) fds.push_back(l);
  std::filesystem::remove(out);
  EXPECT_EQ(fds, (std::vector<std::string>{"0", "1", "2"}));
}

// The console's start (console_process.cpp): below the run, normal scheduling, nice 10, for
// the program and every thread it starts.
TEST(ChildProcess, ANiceChildRunsAtThatNiceWithNormalScheduling) {
  const std::string out = (std::filesystem::temp_directory_path() / ("despin-nice-" + std::to_string(getpid()))).string();
  {
    // /proc/PID/stat field 19 (nice) and 41 (policy), counted from the state after ") ".
    ChildProcess c("nice", "/bin/sh", {"-c", "sed 's/.*) //' /proc/$$/stat | cut -d' ' -f17,39"}, out, 10);
    ASSERT_TRUE(c.wait_exit(std::chrono::seconds(10)));
    EXPECT_TRUE(c.exited_cleanly());
  }
  std::ifstream f(out);
  std::string nice, policy;
  f >> nice >> policy;
  std::filesystem::remove(out);
  EXPECT_EQ(nice, "10");
  EXPECT_EQ(policy, "0");  // SCHED_OTHER
}

TEST(RunReport, StageLatenciesComeFromTheArrivalTimes) {
  PulseArrivals a;
  const int64_t ms = 1'000'000;
  for (uint64_t k = 0; k < 4; ++k) {
    const int64_t t0 = static_cast<int64_t>(k) * 20 * ms;
    a.state(k, t0);
    a.state_written(k, 1'000 * ms + t0 - 2 * ms * static_cast<int64_t>(k % 2));  // another clock
    a.disturbance(k, t0 + 1 * ms);
    a.aim(k, t0 + 5 * ms);
    a.result(k, t0 + 7 * ms);
    a.aim(k, t0 + 9 * ms);  // a repeat: the first arrival counts
  }
  a.state(4, 80 * ms);
  a.state_written(4, 1'080 * ms);
  const StageLatencies l = stage_latencies(a.all(), 4);
  EXPECT_EQ(l.state_to_disturbance.count, 4u);
  EXPECT_DOUBLE_EQ(l.state_to_disturbance.p50_ms, 1.0);
  EXPECT_DOUBLE_EQ(l.state_to_aim.max_ms, 5.0);
  EXPECT_DOUBLE_EQ(l.inputs_to_result.p99_ms, 2.0);  // from the last input (the aim)
  EXPECT_DOUBLE_EQ(l.state_to_result.mean_ms, 7.0);
  EXPECT_DOUBLE_EQ(l.result_to_next_state.p50_ms, 13.0);
  EXPECT_EQ(l.state_interval.count, 4u);  // 0->1 .. 3->4, from the written times
  EXPECT_DOUBLE_EQ(l.state_interval.max_ms, 22.0);
  EXPECT_DOUBLE_EQ(l.state_interval.p50_ms, 18.0);

  RunFigures f;
  f.pacing = "lockstep";
  f.pulses = 4;
  f.wall_time_s = 0.08;
  f.latency = l;
  const auto j = to_json(f);
  EXPECT_DOUBLE_EQ(j["pulses_per_s"].get<double>(), 50.0);
  EXPECT_EQ(j["latency_ms"]["state_to_aim"]["count"].get<size_t>(), 4u);
  EXPECT_DOUBLE_EQ(j["latency_ms"]["state_interval"]["p50_ms"].get<double>(), 18.0);
}
