// A service's durable state as a journal of what it applied (docs/faults.md): an append-only
// text file, one header line naming the run (kind, target id, scenario hash) and then one
// entry per applied step. A service killed mid-run and started again with the same file
// replays the entries through its own code and continues exactly where the dead one was (its
// cores are deterministic: the same inputs in the same order give the same bits). Each
// append is one write(2) of whole lines, so a kill leaves whole entries and at most one cut
// tail, which open() drops. Numbers are hexadecimal floating point (exact). No fsync: it
// survives the death of the process, not of the machine.
#pragma once

#include <string>
#include <vector>

namespace despin::services {

class StateJournal {
 public:
  // Opens (creates) PATH for the run `header` ("<kind> <target id> <scenario hash>"). The
  // entries of a journal of the same run are kept and returned by entries(); a journal of
  // another run is emptied (`other_run()` says so); a cut last line is dropped. Throws
  // std::runtime_error "<path>: ..." when it cannot be read or written.
  StateJournal(std::string path, const std::string& header);
  ~StateJournal();
  StateJournal(const StateJournal&) = delete;
  StateJournal& operator=(const StateJournal&) = delete;

  const std::vector<std::string>& entries() const { return entries_; }  // the lines, in order
  bool other_run() const { return other_run_; }
  const std::string& path() const { return path_; }
  // Appends `lines` (each without '\n') in one write. Throws on a short write.
  void append(const std::vector<std::string>& lines);

 private:
  std::string path_;
  int fd_ = -1;
  std::vector<std::string> entries_;
  bool other_run_ = false;
};

// Exact text form of a double ("%a") and back; parse_hex throws std::runtime_error naming
// the word when it is not a number.
std::string hex(double v);
double parse_hex(const std::string& word);
// The words of an entry line.
std::vector<std::string> words(const std::string& line);

}  // namespace despin::services
