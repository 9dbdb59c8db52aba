#pragma once
// The default simulated session (DESIGN.md §6) and the scenario JSON format
// "rinscal-scenario/1" (docs/formats.md).

#include "rinscal/simulator.h"

namespace rinscal {

// Paper-grade sensors (Section 5): RLG 0.003 deg/h (100 s, 1 sigma), i.e.
// ARW 0.0005 deg/sqrt(h); quartz accelerometers 20 ug (1 s, 1 sigma).
SensorGrade paper_grade_sensors();
// Error magnitudes of the "Reference Values" column of Table 4 (scale factors,
// lever arms: DESIGN.md §6 sizes).
ImuErrors table4_truth();
// Beijing, Table 2 path, 1000 Hz, 1800 s, paper-grade sensors, Table 4 errors.
Scenario default_scenario();

}  // namespace rinscal
