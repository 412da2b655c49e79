// despin-recorder: see README.md and recorder_cli.cpp.
#include "recorder_cli.hpp"

int main(int argc, char** argv) { return despin::ground::recorder_main(argc, argv); }
