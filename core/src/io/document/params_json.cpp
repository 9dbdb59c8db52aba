#include "rinscal/io/document/params_json.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "errors_object.h"
#include "rinscal/io/document/document_file.h"
#include "rinscal/math/units.h"

namespace rinscal {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "rinscal-params/1";

// The accelerometer delay, added after the first files: written where the
// value or its sigma is not zero, and a file without it reads as 0, not
// estimated.
bool has_timing(const ParameterSet& set) {
  return set.value.accel_delay_s != 0.0 || (set.sigma && set.sigma->accel_delay_s != 0.0);
}
json timing_json(const ImuErrors& e) {
  return {{"accel_delay_us", detail::user_number(e.accel_delay_s, units::to_us, units::us)}};
}

// JSON has no NaN or infinity (nlohmann would write null): refuse rather than write an unreadable file.
void check_finite(const ImuErrors& e, const char* prefix) {
  const CalibVector x = e.to_vector();
  for (int i = 0; i < kNumCalibParams; ++i)
    if (!std::isfinite(x[i]))
      throw ParamsError(std::string(prefix) + calib_param_names()[i] + ": cannot write a non-finite value");
  if (!std::isfinite(e.accel_delay_s))
    throw ParamsError(std::string(prefix) + "timing.accel_delay_us: cannot write a non-finite value");
}

}  // namespace

std::string params_to_json(const ParameterSet& set) {
  check_finite(set.value, "");
  if (set.sigma) check_finite(*set.sigma, "sigma.");
  json j = {{"format", kFormat}};
  j.update(detail::errors_json(set.value));
  if (has_timing(set)) j["timing"] = timing_json(set.value);
  if (set.sigma) {
    j["sigma"] = detail::errors_json(*set.sigma);
    if (has_timing(set)) j["sigma"]["timing"] = timing_json(*set.sigma);
  }
  return j.dump(2) + "\n";
}

ParameterSet params_from_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors, and overflow such as 1e999
    throw ParamsError(std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw ParamsError("top level: expected an object");
  const auto fmt = j.find("format");
  if (fmt == j.end() || !fmt->is_string())
    throw ParamsError(std::string("format: missing (expected \"") + kFormat + "\")");
  if (*fmt != kFormat)
    throw ParamsError("format: unknown format \"" + fmt->get<std::string>() + "\" (expected \"" + kFormat +
                      "\")");
  ParameterSet set;
  set.value = detail::errors_from_json(j, "", false);
  const auto sigma = j.find("sigma");
  if (sigma != j.end()) {
    if (!sigma->is_object()) throw ParamsError("sigma: expected an object");
    for (const auto& item : sigma->items())
      if (item.key() != "gyro" && item.key() != "accel" && item.key() != "outer_lever_arm_mm" &&
          item.key() != "timing")
        throw ParamsError("sigma." + item.key() + ": unknown field");
    set.sigma = detail::errors_from_json(*sigma, "sigma.", true);
  }
  return set;
}

ParameterSet load_params(const std::string& filename) {
  return load_document<ParamsError>(filename, params_from_json);
}

void save_params(const ParameterSet& set, const std::string& filename) {
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  out << params_to_json(set);
  out.flush();
  if (!out) throw ParamsError(filename + ": cannot write");
}

}  // namespace rinscal
