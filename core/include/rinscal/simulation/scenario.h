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
// The shipped thermal example (resources/scenarios/thermal-example.json): the
// default scenario's unit with a thermal truth of a navigation-grade FOG and
// quartz-accelerometer IMU, about 20 degC, warming up from 20 to 36 degC
// (tau 600 s, +15 degC over the 1800 s session).
Scenario thermal_example_scenario();

// One plateau of a chamber campaign: the unit held at temperature_c for the
// whole session, its parameters scenario.thermal.at(scenario.truth,
// temperature_c) (the truth stays that at thermal.reference_c); everything
// else, the seeds included, as given. For a campaign:
//   Scenario base = thermal_example_scenario();  // or any scenario with its thermal truth set
//   base.seeds = seeds_from_base(k);             // independent noise per plateau
//   Simulator sim(at_plateau(base, -20.0));
Scenario at_plateau(Scenario scenario, double temperature_c);

}  // namespace rinscal
