// despin-replay: see README.md and replay_cli.cpp.
#include "replay_cli.hpp"

int main(int argc, char** argv) { return despin::ground::replay_main(argc, argv); }
