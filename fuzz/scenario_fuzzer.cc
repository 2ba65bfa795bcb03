// libFuzzer target: the scenario parser must reject bad input with a
// ScenarioError and never crash or hang. What it accepts must keep the
// promises later code relies on, checked here independently of Validate
// (which ParseScenario runs itself): every start inside the region at its
// radius, H and every gradient finite at the starts, and the YAML writer's
// output parsing back to the same scenario. A broken promise aborts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "umbra/core/controller.h"
#include "umbra/core/objective.h"
#include "umbra/core/scenario.h"
#include "umbra/core/simulation.h"

namespace {

void Require(bool promise, const char* what) {
  if (promise) return;
  std::fprintf(stderr, "validation gap: %s\n", what);
  std::abort();
}

void CheckAccepted(const umbra::Scenario& scenario) {
  const double tolerance_m = 1e-9 * scenario.region.Diameter();
  std::vector<umbra::Vec2> starts;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const umbra::Vec2& start = scenario.robots[i].start;
    for (std::size_t k = 0; k < scenario.region.size(); ++k) {
      Require(umbra::BodyHalfPlane(scenario.region, k, scenario.RadiusOf(i)).Slack(start) >=
                  -tolerance_m,
              "a start outside the region at its radius");
    }
    starts.push_back(start);
  }
  const umbra::Evaluation eval = umbra::Evaluate(umbra::MakeProblem(scenario), starts);
  Require(std::isfinite(eval.H), "H not finite at the starts");
  for (const umbra::AgentTerms& agent : eval.agents)
    Require(agent.gradient.allFinite(), "a gradient not finite");
  const umbra::Scenario again =
      umbra::ParseScenario(umbra::ScenarioToYaml(scenario), "written.yaml");
  Require(umbra::ScenarioToYaml(again) == umbra::ScenarioToYaml(scenario),
          "the written YAML reads back differently");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  umbra::Scenario scenario;
  try {
    scenario = umbra::ParseScenario(text, "fuzz.yaml");
  } catch (const umbra::ScenarioError&) {
    return 0;  // rejected with a message: what bad input should get
  }
  try {
    CheckAccepted(scenario);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "validation gap: an accepted scenario throws later: %s\n", e.what());
    std::abort();
  }
  return 0;
}
