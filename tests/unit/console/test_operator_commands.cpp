// The operator's commands without DDS: the token file's rules (made 0600, refused when others
// may read it), the bearer check, the request body, and what the run's state allows.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "command_token.hpp"
#include "operator_commands.hpp"

namespace despin::console {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

class TokenFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("despin-token-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "console.token").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  std::string path_;
};

TEST_F(TokenFile, IsMadeOwnerOnlyWithARandomTokenAndReadBackTheSame) {
  const CommandToken made = CommandToken::open_or_create(path_);
  EXPECT_TRUE(made.created());
  struct stat st {};
  ASSERT_EQ(::stat(path_.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  std::string token;
  std::getline(std::ifstream(path_), token);
  EXPECT_EQ(token.size(), 64u);  // 32 random bytes, hex
  EXPECT_TRUE(made.accepts("Bearer " + token));
  const CommandToken again = CommandToken::open_or_create(path_);
  EXPECT_FALSE(again.created());
  EXPECT_TRUE(again.accepts("Bearer " + token));
  std::filesystem::remove(path_);
  EXPECT_FALSE(CommandToken::open_or_create(path_).accepts("Bearer " + token));  // a new file, a new token
}

TEST_F(TokenFile, AFileOthersMayReadIsRefusedWithItsMode) {
  std::ofstream(path_) << "0123456789abcdef0123\n";
  ::chmod(path_.c_str(), 0644);
  EXPECT_EQ(error_of([&] { CommandToken::open_or_create(path_); }),
            "--token-file " + path_ + ": mode 0644 lets others read or write it; allowed: 0600 (chmod 600 " + path_ + ")");
  ::chmod(path_.c_str(), 0600);
  EXPECT_TRUE(CommandToken::open_or_create(path_).accepts("Bearer 0123456789abcdef0123"));
  std::ofstream(path_) << "short\n";
  EXPECT_EQ(error_of([&] { CommandToken::open_or_create(path_); }),
            "--token-file " + path_ + ": the token on its first line has 5 characters; allowed 16..256");
  std::filesystem::remove(path_);
  std::filesystem::create_symlink("/etc/passwd", path_);
  EXPECT_EQ(error_of([&] { CommandToken::open_or_create(path_); }),
            "--token-file " + path_ + ": not a regular file (a symlink or a device is refused)");
  EXPECT_NE(error_of([&] { CommandToken::open_or_create((dir_ / "no/such/dir/t").string()); }).find("cannot create"),
            std::string::npos);
}

TEST(BearerToken, OnlyTheExactTokenAfterBearerIsAccepted) {
  const CommandToken t("abcdefghijklmnop");
  EXPECT_TRUE(t.accepts("Bearer abcdefghijklmnop"));
  EXPECT_FALSE(t.accepts(""));
  EXPECT_FALSE(t.accepts("abcdefghijklmnop"));
  EXPECT_FALSE(t.accepts("Bearer abcdefghijklmnoq"));
  EXPECT_FALSE(t.accepts("Bearer abcdefghijklmno"));
  EXPECT_FALSE(t.accepts("Bearer abcdefghijklmnopq"));
  EXPECT_FALSE(t.accepts("Basic abcdefghijklmnop"));
  EXPECT_FALSE(CommandToken("").accepts("Bearer "));
}

TEST(CommandRequest, TheBodyNamesACommandAndItsOperator) {
  const CommandRequest r = parse_command_request(R"({"command": "HOLD_FIRE", "operator": "alice"})");
  EXPECT_EQ(r.command, RunCommandValue::HoldFire);
  EXPECT_EQ(r.operator_name, "alice");
  const auto err = [](const char* body) { return error_of([&] { parse_command_request(body); }); };
  EXPECT_EQ(err("PAUSE"), "the body is not a JSON object");
  EXPECT_EQ(err(R"({"operator": "a"})"), "field \"command\": a string, one of PAUSE, RESUME, STOP, HOLD_FIRE, RELEASE_FIRE");
  EXPECT_EQ(err(R"({"command": "START", "operator": "a"})"),
            "field \"command\": \"START\" is not one of PAUSE, RESUME, STOP, HOLD_FIRE, RELEASE_FIRE");
  EXPECT_EQ(err(R"({"command": "PAUSE", "operator": ""})"), "field \"operator\": 1..64 characters, got 0");
  EXPECT_EQ(err(R"({"command": "PAUSE", "operator": "<script>"})"),
            "field \"operator\": only A-Z a-z 0-9 space . _ @ - are allowed");
  EXPECT_EQ(err(R"({"command": "PAUSE", "operator": "a", "x": 1})"), "unknown field \"x\" (allowed: command, operator)");
}

TEST(RunView, TheRunsStateDecidesWhatAnOperatorMayDo) {
  RunView run;
  EXPECT_EQ(refusal(run, RunCommandValue::Pause), "no run is going on (no RunControl START seen on the domain)");
  run.target_id = "DMSP";
  run.apply(RunCommandValue::Start, false, true);
  EXPECT_EQ(refusal(run, RunCommandValue::Pause), "");
  EXPECT_EQ(refusal(run, RunCommandValue::Resume), "the run is not paused");
  EXPECT_EQ(refusal(run, RunCommandValue::ReleaseFire), "fire is not held");
  run.apply(RunCommandValue::Pause, false, false);
  EXPECT_EQ(refusal(run, RunCommandValue::Pause), "the run is paused already");
  EXPECT_EQ(refusal(run, RunCommandValue::Resume), "");
  run.apply(RunCommandValue::HoldFire, false, false);
  EXPECT_EQ(refusal(run, RunCommandValue::HoldFire), "fire is held already");
  run.apply(RunCommandValue::Resume, true, false);  // fire_held travels with RESUME
  EXPECT_TRUE(run.fire_held);
  EXPECT_FALSE(run.paused);
  run.apply(RunCommandValue::Stop, false, true);
  EXPECT_EQ(refusal(run, RunCommandValue::Stop), "the run has stopped");
  run.apply(RunCommandValue::Start, false, true);  // the supervisor's next run: nothing held over
  EXPECT_FALSE(run.fire_held);
  EXPECT_FALSE(run.stopped);
  EXPECT_EQ(refusal(run, RunCommandValue::Stop), "");
  EXPECT_EQ(run.target_id, "DMSP");
}

TEST(AcknowledgeRequest, TheBodyNamesAnAlarmAndItsOperator) {
  const auto r = parse_acknowledge_request(R"({"alarm_id": "service_silent/despin-tracer", "operator": "alice"})");
  EXPECT_EQ(r.alarm_id, "service_silent/despin-tracer");
  EXPECT_EQ(r.operator_name, "alice");
  EXPECT_THROW(parse_acknowledge_request("[]"), std::invalid_argument);
  EXPECT_THROW(parse_acknowledge_request(R"({"operator": "alice"})"), std::invalid_argument);
  EXPECT_THROW(parse_acknowledge_request(R"({"alarm_id": "", "operator": "alice"})"), std::invalid_argument);
  EXPECT_THROW(parse_acknowledge_request(R"({"alarm_id": "a/b", "operator": "al<ice"})"), std::invalid_argument);
  EXPECT_THROW(parse_acknowledge_request(R"({"alarm_id": "a/b", "operator": "alice", "x": 1})"), std::invalid_argument);
}

TEST(RunStatus, NamesTheRunsStateTheTwinsLastStateAndEachServicesHeartbeat) {
  using nlohmann::json;
  RunView run;
  json j = json::parse(run_status_json(run, {}));
  EXPECT_EQ(j, json::parse(R"({"state": "none", "target_id": "", "fire_held": false, "twin": null, "services": {}})"));
  run.target_id = "DMSP";
  run.apply(RunCommandValue::Start, false, true);
  EXPECT_EQ(json::parse(run_status_json(run, {}))["state"], "running");
  run.apply(RunCommandValue::Pause, true, false);
  j = json::parse(run_status_json(run, LiveView{TwinView{41, 40, 0.5, true, false}, {{"despin-twin", 3, 40}, {"despin-x", 9, 1}}}));
  EXPECT_EQ(j, json::parse(R"({"state": "paused", "target_id": "DMSP", "fire_held": true,
    "twin": {"seq": 41, "pulses_applied": 40, "t_s": 0.5, "hold": true, "end_of_run": false},
    "services": {"despin-twin": {"state": "PAUSED", "last_seq": 40}, "despin-x": {"state": "state 9", "last_seq": 1}}})"));
  run.apply(RunCommandValue::Resume, true, false);
  EXPECT_EQ(json::parse(run_status_json(run, {}))["state"], "running");
  run.apply(RunCommandValue::Stop, false, true);  // stopped wins over paused: nothing goes on
  EXPECT_EQ(json::parse(run_status_json(run, {}))["state"], "stopped");
}

}  // namespace
}  // namespace despin::console
