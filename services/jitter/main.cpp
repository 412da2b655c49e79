// despin-jitter: see README.md beside this file and JitterService::kHelp.
#include "kit/run_service.hpp"
#include "jitter_service.hpp"

int main(int argc, char** argv) { return despin::services::run_service<despin::services::JitterService>(argc, argv); }
