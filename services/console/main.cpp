// despin-console: see README.md and console_cli.cpp.
#include "console_cli.hpp"
#include "log/stderr_lines.hpp"

int main(int argc, char** argv) {
  despin::log::whole_lines_on_stderr();  // one stderr shared by the run's processes
  return despin::console::console_main(argc, argv);
}
