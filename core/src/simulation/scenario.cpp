#include "rinscal/simulation/scenario.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rinscal/io/document/document_file.h"
#include "rinscal/io/document/embedded.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/math/units.h"

namespace rinscal {
namespace {

using nlohmann::json;

const json& member(const json& obj, const char* key, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) throw ScenarioError(where + ": missing field \"" + key + "\"");
  return *it;
}

double number(const json& obj, const char* key, const std::string& where) {
  const json& v = member(obj, key, where);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw ScenarioError(where + "." + key + ": expected a finite number");
  return v.get<double>();
}

const json& object(const json& obj, const char* key, const std::string& where) {
  const json& v = member(obj, key, where);
  if (!v.is_object()) throw ScenarioError(where + "." + key + ": expected an object");
  return v;
}

// Fields added after the first files: absent means the model those files had.
double optional_non_negative(const json& obj, const char* key, const std::string& where) {
  if (!obj.contains(key)) return 0.0;
  const double x = number(obj, key, where);
  if (x < 0.0) throw ScenarioError(where + "." + key + ": must not be negative");
  return x;
}

BiasModel bias_model(const json& obj, const char* key, const std::string& where) {
  if (!obj.contains(key)) return BiasModel::GaussMarkov;
  const json& v = obj[key];
  if (v == "gauss-markov") return BiasModel::GaussMarkov;
  if (v == "flicker") return BiasModel::Flicker;
  throw ScenarioError(where + "." + key + ": expected \"gauss-markov\" or \"flicker\"");
}

}  // namespace

Scenario scenario_from_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors, and overflow such as 1e999
    throw ScenarioError(std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != "rinscal-scenario/1")
    throw ScenarioError("format: expected \"rinscal-scenario/1\"");
  Scenario sc;
  const json& site = object(j, "site", "scenario");
  sc.site.latitude_rad = units::deg(number(site, "latitude_deg", "site"));
  sc.site.longitude_rad = units::deg(number(site, "longitude_deg", "site"));
  sc.site.height_m = number(site, "height_m", "site");
  if (std::abs(sc.site.latitude_rad) > units::deg(89.0))
    throw ScenarioError("site.latitude_deg: must lie within +-89 deg (ENU mechanisation)");
  const json& base = object(j, "base", "scenario");
  sc.heading_rad = units::deg(number(base, "heading_deg", "base"));
  sc.pitch_rad = units::deg(number(base, "pitch_deg", "base"));
  sc.roll_rad = units::deg(number(base, "roll_deg", "base"));
  sc.rate_hz = number(j, "rate_hz", "scenario");
  if (sc.rate_hz < 50.0) throw ScenarioError("rate_hz: must be at least 50 Hz");
  sc.duration_s = number(j, "duration_s", "scenario");
  if (sc.duration_s <= 0.0) throw ScenarioError("duration_s: must be positive");
  const json& path = member(j, "path", "scenario");
  if (path.is_string() && path == "table2") {
    sc.path = table2_path();
  } else if (path.is_object()) {
    try {
      sc.path = path_from_json(path.dump());
    } catch (const PathError& e) {
      throw ScenarioError(std::string("path: ") + e.what());
    }
  } else {
    throw ScenarioError("path: expected \"table2\" or a rinscal-path/1 object");
  }
  const json& s = object(j, "sensors", "scenario");
  SensorGrade& g = sc.sensors;
  g.gyro_arw_rad_sqrt_s = units::deg_per_sqrt_h(number(s, "gyro_arw_deg_sqrt_h", "sensors"));
  g.accel_vrw_m_s_sqrt_s = units::ug_per_sqrt_hz(number(s, "accel_vrw_ug_sqrt_hz", "sensors"));
  g.gyro_bias_instability_rad_s = units::deg_per_h(number(s, "gyro_bias_instability_dph", "sensors"));
  g.gyro_bias_tau_s = number(s, "gyro_bias_tau_s", "sensors");
  g.accel_bias_instability_m_s2 = units::ug(number(s, "accel_bias_instability_ug", "sensors"));
  g.accel_bias_tau_s = number(s, "accel_bias_tau_s", "sensors");
  g.gyro_quantum_rad = units::arcsec(number(s, "gyro_quantum_arcsec", "sensors"));
  g.accel_quantum_m_s = number(s, "accel_quantum_m_s", "sensors");
  // deg/h/sqrt(h) to rad/s/sqrt(s); ug/sqrt(s) to m/s^2/sqrt(s).
  g.gyro_rrw_rad_s_sqrt_s = units::deg_per_h(optional_non_negative(s, "gyro_rrw_deg_h_sqrt_h", "sensors")) /
                            std::sqrt(units::kHour);
  g.accel_rrw_m_s2_sqrt_s = units::ug(optional_non_negative(s, "accel_rrw_ug_sqrt_s", "sensors"));
  g.gyro_bias_model = bias_model(s, "gyro_bias_model", "sensors");
  g.accel_bias_model = bias_model(s, "accel_bias_model", "sensors");
  if (g.gyro_bias_instability_rad_s > 0.0 && !(g.gyro_bias_tau_s > 0.0))
    throw ScenarioError("sensors.gyro_bias_tau_s: must be positive");
  if (g.accel_bias_instability_m_s2 > 0.0 && !(g.accel_bias_tau_s > 0.0))
    throw ScenarioError("sensors.accel_bias_tau_s: must be positive");
  if (j.contains("seeds")) {
    const json& seeds = object(j, "seeds", "scenario");
    auto seed = [&](const char* key) {
      const json& v = member(seeds, key, "seeds");
      if (!v.is_number_unsigned())
        throw ScenarioError(std::string("seeds.") + key + ": expected an unsigned integer");
      return v.get<std::uint64_t>();
    };
    sc.seeds = {seed("gyro_white"), seed("accel_white"), seed("gyro_bias"), seed("accel_bias")};
    if (seeds.contains("gyro_rrw")) sc.seeds.gyro_rrw = seed("gyro_rrw");
    if (seeds.contains("accel_rrw")) sc.seeds.accel_rrw = seed("accel_rrw");
  }
  if (j.contains("unit_serial")) {
    if (!j["unit_serial"].is_string()) throw ScenarioError("unit_serial: expected a string");
    sc.unit_serial = j["unit_serial"].get<std::string>();
  }
  try {
    sc.truth = params_from_json(object(j, "truth", "scenario").dump()).value;
  } catch (const ParamsError& e) {
    throw ScenarioError(std::string("truth: ") + e.what());
  }
  return sc;
}

Scenario load_scenario(const std::string& filename) {
  return load_document<ScenarioError>(filename, scenario_from_json);
}

Scenario default_scenario() {
  return scenario_from_json(std::string(embedded_resource("scenarios/default.json")));
}

Scenario verification_scenario() {
  return scenario_from_json(std::string(embedded_resource("scenarios/verification.json")));
}

}  // namespace rinscal
