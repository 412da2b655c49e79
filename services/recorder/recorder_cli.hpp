// The whole despin-recorder program behind its main.cpp: flags, run, exit status.
#pragma once

namespace despin::ground {

int recorder_main(int argc, char** argv);

}  // namespace despin::ground
