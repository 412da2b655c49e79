#include "rt_processes.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace despin::realtime {

std::vector<RtProcess> realtime_processes(int min_priority, pid_t self) {
  std::vector<RtProcess> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream f(e.path() / "stat");
    std::string line;
    if (!std::getline(f, line)) continue;  // gone meanwhile
    // "pid (comm) state ppid ...": comm may hold spaces and parentheses; it ends at the last ')'.
    const auto open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos || close < open) continue;
    std::istringstream rest(line.substr(close + 2));
    std::vector<std::string> fields;  // fields 3.. of proc(5)
    for (std::string v; rest >> v;) fields.push_back(v);
    if (fields.size() < 39) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    const pid_t ppid = static_cast<pid_t>(std::stol(fields[1]));       // field 4
    const int rt_priority = std::stoi(fields[37]);                      // field 40
    const int policy = std::stoi(fields[38]);                           // field 41
    if (pid == self || ppid == self || pid == 2 || ppid == 2) continue;
    if ((policy == 1 || policy == 2) && rt_priority >= min_priority)
      out.push_back({pid, line.substr(open + 1, close - open - 1), rt_priority});
  }
  return out;
}

}  // namespace despin::realtime
