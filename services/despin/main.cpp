// despin: see README.md and despin_cli.cpp.
#include "despin_cli.hpp"

int main(int argc, char** argv) { return despin::cli::despin_main(argc, argv); }
