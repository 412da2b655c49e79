#include "wire/rejections.hpp"

#include <iostream>

namespace despin::services {

void Rejections::add(const std::string& reason, const std::string& topic, uint64_t seq, const std::string& detail) {
  if (counts_[reason]++ == 0) {
    std::cerr << (who_.empty() ? std::string("despin") : who_) << ": rejected " << topic << " seq " << seq << " ("
              << reason << ")" << (detail.empty() ? "" : ": " + detail) << "; further ones are counted, not logged"
              << std::endl;
  }
}

uint64_t Rejections::total() const {
  uint64_t n = 0;
  for (const auto& [reason, count] : counts_) n += count;
  return n;
}

}  // namespace despin::services
