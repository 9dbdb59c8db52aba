#pragma once
// The ImuErrors-shaped object of rinscal-params/1 ("gyro", "accel",
// "outer_lever_arm_mm", optional "timing"), shared by the formats that hold
// parameter sets or parameter-shaped coefficients (rinscal-params/1,
// rinscal-thermal/1, the scenario's thermal truth): one object, one set of
// field names and user units.

#include <nlohmann/json.hpp>
#include <string>

#include "rinscal/nav/imu.h"

namespace rinscal::detail {

// The object without "timing" (params_json.cpp adds it where it is not zero).
nlohmann::json errors_json(const ImuErrors& e);
// Every field required, unknown ones refused; `prefix` names the object in
// errors ("", "sigma.", "per_c."); a sigma object refuses negative numbers.
// Throws ParamsError.
ImuErrors errors_from_json(const nlohmann::json& j, const std::string& prefix, bool is_sigma);
// `si` as written: the shortest decimal in the user unit that converts back
// to the same double.
double user_number(double si, double (*to_user)(double), double (*from_user)(double));

}  // namespace rinscal::detail
