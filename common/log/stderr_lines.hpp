// Whole lines on stderr. The services of a distributed run share one stderr (the supervisor's
// or a log file); std::cerr is unit-buffered, so every `<<` is its own write() and the pieces
// of two processes' lines interleave mid-line. After whole_lines_on_stderr() std::cerr gathers
// a line and writes it with one write(2) call (a pipe or a regular file keeps such a write in
// one piece up to PIPE_BUF = 4096 bytes), so every logged line stays greppable.
#pragma once

namespace despin::log {

// Idempotent; call first thing in main(). Lines longer than the buffer go out in pieces.
void whole_lines_on_stderr();

}  // namespace despin::log
