// despin-twin: see README.md beside this file and TwinService::kHelp.
#include "kit/run_service.hpp"
#include "twin_service.hpp"

int main(int argc, char** argv) { return despin::services::run_service<despin::services::TwinService>(argc, argv); }
