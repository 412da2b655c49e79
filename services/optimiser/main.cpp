// despin-optimiser: see README.md beside this file and OptimiserService::kHelp.
#include "kit/run_service.hpp"
#include "optimiser_service.hpp"

int main(int argc, char** argv) { return despin::services::run_service<despin::services::OptimiserService>(argc, argv); }
