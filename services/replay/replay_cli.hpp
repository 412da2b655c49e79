// The whole despin-replay program behind its main.cpp: flags, run, exit status.
#pragma once

namespace despin::ground {

int replay_main(int argc, char** argv);

}  // namespace despin::ground
