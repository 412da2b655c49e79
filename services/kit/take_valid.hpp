// take_valid: the one way a service takes a received sample it acts on (docs/security.md,
// "Validation at every subscriber"). Each sample is judged by its content first (the
// validators of wire/sample_checks.hpp) and then by its writer (the topology's publisher of
// the topic, Reader::accept_writers_from); a refused one is counted per reason in
// Rejections, never returned.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dds/reader.hpp"
#include "dds/topics.hpp"
#include "wire/rejections.hpp"
#include "wire/sample_checks.hpp"

namespace despin::services {

// The processes of deploy/topology/despin.topology that publish `type`, by name.
std::vector<std::string> topology_publishers(std::string_view type);

// `r` accepts only the topology's publishers of its topic and `extra` (participant names).
template <class T>
void accept_topology_writers(dds::Reader<T>& r, std::vector<std::string> extra = {}) {
  std::vector<std::string> names = topology_publishers(dds::TopicTraits<T>::type);
  names.insert(names.end(), extra.begin(), extra.end());
  r.accept_writers_from(std::move(names));
}

// A check returns the reason to refuse a sample, "" to skip it without counting (a repeat
// of a sample already used), or nullopt to accept it.
template <class T, class Check>
std::optional<T> take_valid(dds::Reader<T>& r, Rejections& rejected, Check check) {
  while (auto s = r.take()) {
    if (const Rejection why = check(*s)) {
      if (!why->empty()) rejected.add(*why, std::string(dds::TopicTraits<T>::type), s->seq());
      continue;
    }
    if (!r.last_from_accepted_writer()) {
      rejected.add("unexpected_writer", std::string(dds::TopicTraits<T>::type), s->seq(),
                   "its writer's participant '" + r.last_writer_name() +
                       "' does not publish it in deploy/topology/despin.topology");
      continue;
    }
    return s;
  }
  return std::nullopt;
}

}  // namespace despin::services
