// despin-plant's journal entries (docs/faults.md, kit/state_journal.hpp): one line per fired
// pulse, "P <seq> <fired 0|1> <the traced pulse's numbers, hexadecimal>", written before the
// pulse's PlantTruth is published. A restarted plant steps its truth body through them (the
// sensors sample and deliver exactly as before: the same generator draws), so its truth,
// sensor generator and delivery queue are the dead plant's, and it republishes the last
// pulse's truth and delivery.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "trace/ablation_tracer.hpp"

namespace despin::services {

struct PlantJournalEntry {
  uint64_t seq = 0;
  std::optional<trace::PulseOutput> traced;  // nullopt: not fired (held)
};

std::string to_journal_line(const PlantJournalEntry& e);
// Throws std::runtime_error "journal line N: ..." when the line is not a plant entry.
PlantJournalEntry from_journal_line(const std::string& line, size_t n);

}  // namespace despin::services
