// `--ready-fd FD` of a ground process that `despin run` starts before its own participant
// (despin-console, despin-recorder): one line, "ready", written to the inherited descriptor once
// the process's participant and readers exist, then the descriptor closed. The supervisor creates
// its Fast DDS participant only then, so that it is the newcomer: a Cyclone participant that
// meets an existing Fast DDS one drops that one's first endpoint announcements, which Fast DDS
// 2.9 repeats only a second later (docs/console.md, "The START acknowledgement").
#pragma once

namespace despin::ground {

// Throws std::invalid_argument naming the flag when fd >= 0 is not an open descriptor.
void check_ready_fd(int fd);
// Writes "ready\n" to fd and closes it; nothing for fd < 0. A reader already gone costs EPIPE
// (SIGPIPE is ignored), not the process.
void tell_ready(int fd);

}  // namespace despin::ground
