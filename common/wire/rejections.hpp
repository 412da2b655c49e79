// Rejections: the samples a subscriber refused, counted per reason (wire/sample_checks.hpp), each
// reason said once on stderr with the first offending sample. Published in ServiceStatus
// (rejected_reasons / rejected_counts) and gathered into summary.json rejected_samples.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace despin::services {

class Rejections {
 public:
  Rejections() = default;
  explicit Rejections(std::string who) : who_(std::move(who)) {}
  void set_who(std::string who) { who_ = std::move(who); }
  // Counts one rejected sample; the first of each reason is logged: "<who>: rejected <topic>
  // seq <seq> (<reason>): <detail>; further ones counted".
  void add(const std::string& reason, const std::string& topic, uint64_t seq, const std::string& detail = {});
  const std::map<std::string, uint64_t>& counts() const { return counts_; }
  uint64_t total() const;

 private:
  std::string who_;
  std::map<std::string, uint64_t> counts_;
};

}  // namespace despin::services
