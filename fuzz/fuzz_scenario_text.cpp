// Fuzzes the scenario text loader: parse, defaults, validation (everything load_scenario does
// after reading the file). Any input must end in a ScenarioError or a valid scenario.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenario/scenario_defaults.hpp"
#include "scenario/scenario_validate.hpp"
#include "scenario/text_file.hpp"

// As if the input were a file beside tests/data/scenarios/minimal.pbtxt, so the seed's relative
// paths reach the real material library, mesh and profile tables.
const char* const kSource = DESPIN_SOURCE_DIR "/tests/data/scenarios/fuzz_input.pbtxt";

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace despin::scenario;
  if (size > (1u << 16)) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Problems problems(kSource);
  Scenario proto;
  if (!parse_text_format(text, proto, problems)) return 0;
  fill_defaults(proto, kSource);
  ValidatedInputs inputs;
  validate_scenario(proto, problems, inputs);
  return 0;
}
