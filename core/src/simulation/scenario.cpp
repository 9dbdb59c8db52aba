#include "rinscal/simulation/scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../io/document/errors_object.h"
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
double optional_number(const json& obj, const char* key, const std::string& where) {
  return obj.contains(key) ? number(obj, key, where) : 0.0;
}

double optional_non_negative(const json& obj, const char* key, const std::string& where) {
  const double x = optional_number(obj, key, where);
  if (x < 0.0) throw ScenarioError(where + "." + key + ": must not be negative");
  return x;
}

// A delay of the sensors' own clocks, in s: finite and within a second, far
// beyond any real one (and keeping every time the simulator evaluates finite).
double optional_delay_s(const json& obj, const char* key, const std::string& where, double (*to_s)(double)) {
  const double delay_s = to_s(optional_number(obj, key, where));
  if (std::abs(delay_s) > 1.0) throw ScenarioError(where + "." + key + ": must lie within +-1 s");
  return delay_s;
}

Vec3 optional_vector3(const json& obj, const char* key, const std::string& where) {
  if (!obj.contains(key)) return Vec3::Zero();
  const json& v = obj[key];
  Vec3 x;
  bool ok = v.is_array() && v.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    ok = v[i].is_number() && std::isfinite(v[i].get<double>());
    if (ok) x[static_cast<int>(i)] = v[i].get<double>();
  }
  if (!ok) throw ScenarioError(where + "." + key + ": expected an array of 3 finite numbers (x, y, z)");
  return x;
}

// The sections for the effects beyond the error model refuse fields they do
// not know: a misspelt one would leave its effect off unnoticed.
const json& section(const json& obj, const char* key, const std::string& where,
                    std::initializer_list<const char*> known) {
  const json& v = object(obj, key, where);
  const std::string name = where == "scenario" ? std::string(key) : where + "." + key;
  for (const auto& item : v.items()) {
    if (std::find_if(known.begin(), known.end(), [&](const char* k) { return item.key() == k; }) !=
        known.end())
      continue;
    std::string list;
    for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    throw ScenarioError(name + "." + item.key() + ": unknown field (expected " + list + ")");
  }
  return v;
}

SensorTiming sensor_timing(const json& j) {
  SensorTiming t;
  if (!j.contains("timing")) return t;
  const json& timing = section(j, "timing", "scenario", {"accel_delay_us"});
  t.accel_delay_s = optional_delay_s(timing, "accel_delay_us", "timing", units::us);
  return t;
}

// One sensor triad's drift, "warm_up.gyro" in deg/h or "warm_up.accel" in ug:
// rate_<unit>_per_h, amplitude_<unit>, tau_s.
WarmUpDrift warm_up_drift(const json& warm_up, const char* triad, const char* rate_key,
                          const char* amplitude_key, double si_per_unit) {
  WarmUpDrift d;
  if (!warm_up.contains(triad)) return d;
  const std::string where = std::string("warm_up.") + triad;
  const json& o = section(warm_up, triad, "warm_up", {rate_key, amplitude_key, "tau_s"});
  d.rate_per_s = optional_vector3(o, rate_key, where) * (si_per_unit / units::kHour);
  d.amplitude = optional_vector3(o, amplitude_key, where) * si_per_unit;
  if (o.contains("tau_s")) {
    d.tau_s = number(o, "tau_s", where);
    if (!(d.tau_s > 0.0)) throw ScenarioError(where + ".tau_s: must be positive");
  } else if (!d.amplitude.isZero()) {
    throw ScenarioError(where + ": missing field \"tau_s\" (the time constant of " + amplitude_key + ")");
  }
  return d;
}

GimbalErrors gimbal_errors(const json& j) {
  GimbalErrors e;
  if (!j.contains("gimbal")) return e;
  const json& g = section(j, "gimbal", "scenario",
                          {"inner_non_orthogonality_arcsec", "encoder_scale_ppm", "encoder_delay_ms"});
  const double gamma = optional_number(g, "inner_non_orthogonality_arcsec", "gimbal");
  if (!(std::abs(gamma) < 324000.0))
    throw ScenarioError(
        "gimbal.inner_non_orthogonality_arcsec: must be less than 90 deg (324000 arcsec) in size");
  e.inner_non_orthogonality_rad = units::arcsec(gamma);
  if (g.contains("encoder_scale_ppm")) {
    const json& scale = section(g, "encoder_scale_ppm", "gimbal", {"outer", "inner"});
    const auto axis_scale = [&](const char* axis) {
      const double ppm = optional_number(scale, axis, "gimbal.encoder_scale_ppm");
      if (!(ppm > -1e6))
        throw ScenarioError(std::string("gimbal.encoder_scale_ppm.") + axis +
                            ": must be above -1000000 (an encoder turns with its axis)");
      return units::ppm(ppm);
    };
    e.outer_encoder_scale = axis_scale("outer");
    e.inner_encoder_scale = axis_scale("inner");
  }
  e.encoder_delay_s = optional_delay_s(g, "encoder_delay_ms", "gimbal", units::ms);
  return e;
}

double temperature(const json& obj, const char* key, const std::string& where) {
  const double c = number(obj, key, where);
  if (!(c >= kMinTemperatureC && c <= kMaxTemperatureC))
    throw ScenarioError(where + "." + key + ": must lie within " +
                        std::to_string(static_cast<int>(kMinTemperatureC)) + " to " +
                        std::to_string(static_cast<int>(kMaxTemperatureC)) + " degC");
  return c;
}

TemperatureProfile temperature_profile(const json& j) {
  const json& t = object(j, "temperature", "scenario");
  const json& kind = member(t, "profile", "temperature");
  if (kind == "constant") {
    section(j, "temperature", "scenario", {"profile", "c"});
    return TemperatureProfile::constant(temperature(t, "c", "temperature"));
  }
  if (kind == "ramp") {
    section(j, "temperature", "scenario", {"profile", "start_c", "end_c", "start_s", "end_s"});
    const TemperatureProfile p = TemperatureProfile::ramp(
        temperature(t, "start_c", "temperature"), temperature(t, "end_c", "temperature"),
        number(t, "start_s", "temperature"), number(t, "end_s", "temperature"));
    if (!(p.end_s > p.start_s)) throw ScenarioError("temperature.end_s: must be after start_s");
    return p;
  }
  if (kind == "warm_up") {
    section(j, "temperature", "scenario", {"profile", "start_c", "end_c", "tau_s"});
    const TemperatureProfile p = TemperatureProfile::warm_up(temperature(t, "start_c", "temperature"),
                                                             temperature(t, "end_c", "temperature"),
                                                             number(t, "tau_s", "temperature"));
    if (!(p.tau_s > 0.0)) throw ScenarioError("temperature.tau_s: must be positive");
    return p;
  }
  throw ScenarioError("temperature.profile: expected \"constant\", \"ramp\" or \"warm_up\"");
}

// One coefficient object of "thermal": rinscal-params/1-shaped, each field in
// its user unit per degC (per_c) or per degC^2 (per_c2).
ImuErrors thermal_coefficients(const json& thermal, const char* key) {
  const std::string where = std::string("thermal.") + key;
  const json& o = object(thermal, key, "thermal");
  if (o.contains("timing"))
    throw ScenarioError(where + ".timing: the simulated accelerometer delay does not follow temperature");
  ImuErrors e;
  try {
    e = detail::errors_from_json(o, where + ".", false);
  } catch (const ParamsError& err) {
    throw ScenarioError(err.what());
  }
  if (!e.outer_lever_arm.isZero(0.0))
    throw ScenarioError(where +
                        ".outer_lever_arm_mm: must be zero (the simulator holds the outer lever arm fixed)");
  return e;
}

ThermalCoefficients thermal_truth(const json& j) {
  const json& t =
      section(j, "thermal", "scenario", {"reference_c", "per_c", "per_c2", "gyro_bias_dph_per_c_per_min"});
  ThermalCoefficients k;
  k.reference_c = temperature(t, "reference_c", "thermal");
  k.per_c = thermal_coefficients(t, "per_c");
  if (t.contains("per_c2")) k.per_c2 = thermal_coefficients(t, "per_c2");
  // deg/h per degC/min: rad/s per degC/s is 60 times the deg/h in rad/s.
  k.gyro_bias_per_c_per_s =
      optional_vector3(t, "gyro_bias_dph_per_c_per_min", "thermal") * (units::deg_per_h(1.0) * 60.0);
  return k;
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
  sc.timing = sensor_timing(j);
  if (j.contains("warm_up")) {
    const json& warm_up = section(j, "warm_up", "scenario", {"gyro", "accel"});
    sc.gyro_warm_up =
        warm_up_drift(warm_up, "gyro", "rate_dph_per_h", "amplitude_dph", units::deg_per_h(1.0));
    sc.accel_warm_up = warm_up_drift(warm_up, "accel", "rate_ug_per_h", "amplitude_ug", units::ug(1.0));
  }
  sc.gimbal_errors = gimbal_errors(j);
  if (j.contains("base_vibration")) {
    const json& b = section(j, "base_vibration", "scenario", {"velocity_rms_mm_s", "band_hz"});
    sc.base_vibration.velocity_rms_m_s =
        1e-3 * optional_non_negative(b, "velocity_rms_mm_s", "base_vibration");
    if (b.contains("band_hz")) {
      const json& band = b["band_hz"];
      const bool ok = band.is_array() && band.size() == 2 && band[0].is_number() && band[1].is_number() &&
                      band[0].get<double>() > 0.0 && band[1].get<double>() >= band[0].get<double>() &&
                      std::isfinite(band[1].get<double>());
      if (!ok) throw ScenarioError("base_vibration.band_hz: expected [low, high] with 0 < low <= high");
      sc.base_vibration.low_hz = band[0].get<double>();
      sc.base_vibration.high_hz = band[1].get<double>();
    }
  }
  if (j.contains("temperature")) sc.temperature = temperature_profile(j);
  if (j.contains("thermal")) {
    if (!sc.temperature.known())
      throw ScenarioError("thermal: needs a \"temperature\" section, the profile the parameters follow");
    sc.thermal = thermal_truth(j);
  }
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
    if (seeds.contains("base_vibration")) sc.seeds.base_vibration = seed("base_vibration");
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
  // One place for the simulated delay: the simulator shifts the
  // accelerometers' integration interval by timing.accel_delay_us.
  if (sc.truth.accel_delay_s != 0.0)
    throw ScenarioError("truth.timing: give the accelerometer delay as the scenario's timing.accel_delay_us");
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

Scenario thermal_example_scenario() {
  return scenario_from_json(std::string(embedded_resource("scenarios/thermal-example.json")));
}

Scenario at_plateau(Scenario scenario, double temperature_c) {
  scenario.temperature = TemperatureProfile::constant(temperature_c);
  return scenario;
}

}  // namespace rinscal
