// despin-plant: see README.md beside this file and PlantService::kHelp.
#include "kit/run_service.hpp"
#include "plant_service.hpp"

int main(int argc, char** argv) { return despin::services::run_service<despin::services::PlantService>(argc, argv); }
