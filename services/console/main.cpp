// despin-console: see README.md and console_cli.cpp.
#include "console_cli.hpp"

int main(int argc, char** argv) { return despin::console::console_main(argc, argv); }
