// despin: see README.md and despin_cli.cpp.
#include "despin_cli.hpp"
#include "log/stderr_lines.hpp"

int main(int argc, char** argv) {
  despin::log::whole_lines_on_stderr();  // one stderr shared by the run's processes
  return despin::cli::despin_main(argc, argv);
}
