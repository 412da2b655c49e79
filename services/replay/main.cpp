// despin-replay: see README.md and replay_cli.cpp.
#include "replay_cli.hpp"
#include "log/stderr_lines.hpp"

int main(int argc, char** argv) {
  despin::log::whole_lines_on_stderr();  // one stderr shared by the run's processes
  return despin::ground::replay_main(argc, argv);
}
