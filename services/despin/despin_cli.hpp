// The whole despin program behind its main.cpp: flags, run, exit status.
#pragma once

namespace despin::cli {

int despin_main(int argc, char** argv);

}  // namespace despin::cli
