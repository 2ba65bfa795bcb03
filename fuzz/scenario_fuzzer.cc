// libFuzzer target: the scenario parser must reject bad input with a
// ScenarioError and never crash, hang or accept a scenario that fails Validate.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "umbra/core/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const umbra::Scenario scenario = umbra::ParseScenario(text, "fuzz.yaml");
    scenario.Validate();  // whatever parses must be valid
  } catch (const umbra::ScenarioError&) {
  } catch (const std::invalid_argument&) {
    std::abort();  // parsed but invalid: a validation gap
  }
  return 0;
}
