#include "host_placement.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "topology/topology.hpp"

namespace despin::services {

namespace {

std::string find_ip_binary() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"})
    if (access(p, X_OK) == 0) return p;
  throw std::runtime_error("a rig file needs the ip command (iproute2): not found in /usr/sbin, /sbin, /usr/bin, /bin");
}

std::string known_hosts() {
  std::string out;
  for (const auto& p : topology::despin_topology().process())
    if (out.find(p.host()) == std::string::npos) out += (out.empty() ? "" : ", ") + p.host();
  return out;
}

bool topology_host(const std::string& name) {
  for (const auto& p : topology::despin_topology().process())
    if (p.host() == name) return true;
  return false;
}

RigHost parse_host_line(std::istringstream& in, const std::string& where) {
  RigHost h;
  if (!(in >> h.name)) throw std::runtime_error(where + ": host: a name is needed (" + known_hosts() + ")");
  if (!topology_host(h.name))
    throw std::runtime_error(where + ": host " + h.name + ": not a host of the topology (" + known_hosts() + ")");
  std::map<std::string, std::string*> fields{{"netns", &h.netns}, {"address", &h.address},
                                             {"fastdds", &h.fastdds_profile}, {"cyclonedds", &h.cyclonedds_profile}};
  std::string kv;
  while (in >> kv) {
    const auto eq = kv.find('=');
    const auto it = fields.find(kv.substr(0, eq));
    if (eq == std::string::npos || it == fields.end() || eq + 1 == kv.size())
      throw std::runtime_error(where + ": '" + kv + "': expected netns=, address=, fastdds= or cyclonedds= with a value");
    *it->second = kv.substr(eq + 1);
  }
  for (const auto& [key, value] : fields)
    if (value->empty()) throw std::runtime_error(where + ": host " + h.name + ": " + key + "= is missing");
  for (const std::string* f : {&h.fastdds_profile, &h.cyclonedds_profile})
    if (access(f->c_str(), R_OK) != 0) throw std::runtime_error(where + ": host " + h.name + ": cannot read " + *f);
  return h;
}

}  // namespace

HostPlacement::HostPlacement(const std::string& rig_file, const std::vector<std::string>& place) {
  std::ifstream f(rig_file);
  if (!f) throw std::runtime_error("cannot read the rig file " + rig_file);
  std::string line;
  for (int n = 1; std::getline(f, line); ++n) {
    std::istringstream in(line.substr(0, line.find('#')));
    std::string word;
    if (!(in >> word)) continue;
    const std::string where = rig_file + ":" + std::to_string(n);
    if (word != "host") throw std::runtime_error(where + ": '" + word + "': expected 'host NAME netns=... ...'");
    RigHost h = parse_host_line(in, where);
    if (hosts_.count(h.name)) throw std::runtime_error(where + ": host " + h.name + " is given twice");
    hosts_[h.name] = std::move(h);
  }
  for (const auto& p : topology::despin_topology().process()) {
    if (p.launch() != topology::BY_HAND && !hosts_.count(p.host()))
      throw std::runtime_error(rig_file + ": host " + p.host() + " (of " + p.name() + ") is missing");
  }
  for (const std::string& o : place) {
    const auto eq = o.find('=');
    const std::string name = o.substr(0, eq), host = eq == std::string::npos ? "" : o.substr(eq + 1);
    if (host.empty()) throw std::runtime_error("--place " + o + ": expected PROCESS=HOST");
    topology::process(name);  // throws listing the processes
    if (!hosts_.count(host)) throw std::runtime_error("--place " + o + ": host " + host + " is not in " + rig_file);
    place_[name] = host;
  }
  ip_ = find_ip_binary();
}

const std::string& HostPlacement::host_of(const std::string& process) const {
  const auto it = place_.find(process);
  return it != place_.end() ? it->second : topology::process(process).host();
}

const RigHost& HostPlacement::host(const std::string& process) const {
  const auto it = hosts_.find(host_of(process));
  if (it == hosts_.end()) throw std::logic_error("HostPlacement::host without a rig host for " + process);
  return it->second;
}

LaunchCommand HostPlacement::launch(const std::string& process, const std::string& path,
                                    std::vector<std::string> args) const {
  if (!active()) return {path, std::move(args)};
  const RigHost& h = host(process);
  std::vector<std::string> argv{"netns", "exec", h.netns};
  if (topology::process(process).vendor() == topology::CYCLONE_DDS) {
    argv.insert(argv.end(), {"/usr/bin/env", "CYCLONEDDS_URI=file://" + h.cyclonedds_profile});
  } else {
    bool profile_set = false;
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == "--dds-profile") {
        args[i + 1] = h.fastdds_profile;
        profile_set = true;
      }
    }
    if (!profile_set) args.insert(args.end(), {"--dds-profile", h.fastdds_profile});
    args.push_back("--dds-allow-lan");  // the rig profile binds to the host's rig address only
  }
  argv.push_back(path);
  argv.insert(argv.end(), args.begin(), args.end());
  return {ip_, std::move(argv)};
}

void HostPlacement::enter(const std::string& process) const {
  if (!active()) return;
  const RigHost& h = host(process);
  const std::string ns = "/run/netns/" + h.netns;
  struct stat want{}, self{};
  if (stat(ns.c_str(), &want) != 0)
    throw std::runtime_error("network namespace " + h.netns + " of host " + h.name + ": " + std::strerror(errno));
  if (stat("/proc/self/ns/net", &self) == 0 && self.st_ino == want.st_ino && self.st_dev == want.st_dev) return;
  const int fd = open(ns.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || setns(fd, CLONE_NEWNET) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) close(fd);
    throw std::runtime_error("cannot enter network namespace " + h.netns + " (host " + h.name + " of " + process +
                             "): " + why + " (needs CAP_SYS_ADMIN)");
  }
  close(fd);
}

std::string HostPlacement::describe(const std::vector<std::string>& processes) const {
  std::string out;
  for (const auto& p : processes) {
    out += (out.empty() ? "" : ", ") + p + "@" + host_of(p);
    if (active()) out += " (" + host(p).netns + ")";
  }
  return out;
}

Launcher run_launcher(const HostPlacement& hosts, int rt_priority) {
  return [&hosts, rt_priority](const std::string& name, const std::string& path, std::vector<std::string> args) {
    LaunchCommand c = hosts.launch(name, path, std::move(args));
    if (rt_priority > 0 && name == "despin-recorder") c = with_normal_scheduling(std::move(c));
    return c;
  };
}

}  // namespace despin::services
