#pragma once
// A calibration's values as people read them, shared by the acceptance
// report and the window's tables: the scheme, a parameter group's title, a
// value and a limit in user units, and the row order of the paper's Table 4.
// In the language installed (language.h).

#include <QString>
#include <vector>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/nav/imu.h"

namespace rinscal::report {

// "backtracking, 3 round(s)" or "traditional (one forward pass)".
QString schemeText(Scheme scheme, int rounds);

// The session's temperature (CalibrationResult::temperature): "mean 20.00 °C,
// span 0.40 °C, rate +1.20 °C/h", or "not in the log".
QString temperatureText(const SessionTemperature& temperature);

// A value in user units as the report prints it (fixed decimals per group:
// 5 for gyro bias in deg/h, 3 for every other group).
QString formatUserValue(double value_user, ParamGroup group);

// param_group_title(): "Gyro bias", "陀螺零偏".
QString paramGroupTitle(ParamGroup group);

// Parameter indices in the row order of the paper's Table 4: gyro, then
// accelerometer, then lever arms; state order inside a group.
std::vector<int> table4Order();

// A limit as the report prints it: "σ ≤ 0.01; |Δ| ≤ 0.02" in the group's unit, "—" for none.
QString formatLimit(const ParamLimit& limit, ParamGroup group);

}  // namespace rinscal::report
