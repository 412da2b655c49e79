// despin-recorder: see README.md and recorder_cli.cpp.
#include "recorder_cli.hpp"
#include "log/stderr_lines.hpp"

int main(int argc, char** argv) {
  despin::log::whole_lines_on_stderr();  // one stderr shared by the run's processes
  return despin::ground::recorder_main(argc, argv);
}
