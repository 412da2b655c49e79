// despin-tracer: see README.md beside this file and TracerService::kHelp.
#include "kit/run_service.hpp"
#include "tracer_service.hpp"

int main(int argc, char** argv) { return despin::services::run_service<despin::services::TracerService>(argc, argv); }
