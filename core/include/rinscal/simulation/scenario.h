#pragma once
// Simulated sessions: the scenario JSON format "rinscal-scenario/1"
// (docs/formats.md) and the embedded default (resources/scenarios/default.json:
// Table 2 path, paper-grade sensors, Table 4-sized errors, Beijing; docs/design.md §6).

#include <stdexcept>
#include <string>

#include "rinscal/simulation/simulator.h"

namespace rinscal {

struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Scenario scenario_from_json(const std::string& text);
Scenario load_scenario(const std::string& filename);  // errors name the file
Scenario default_scenario();
// The shipped verification scenario (resources/scenarios/verification.json):
// 4 h on the static base with the 16-position rotation modulation, 200 Hz,
// the default scenario's sensors and errors.
Scenario verification_scenario();

}  // namespace rinscal
