#include "rinscal/io/document/thermal_file.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "errors_object.h"
#include "rinscal/io/document/document_file.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/math/units.h"

namespace rinscal {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "rinscal-thermal/1";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void fail(const std::string& field, const std::string& msg) {
  throw ThermalFileError(field + ": " + msg);
}

// --- writing ---

json number_or_null(double x) { return std::isnan(x) ? json(nullptr) : json(x); }

void check_finite(double x, const std::string& field) {
  if (!std::isfinite(x)) throw ThermalFileError(field + ": cannot write a non-finite value");
}

// The params-shaped object, with "timing" where the model has the delay.
json errors_object(const ThermalVector& x, bool with_delay, const std::string& field) {
  for (int p = 0; p < kNumThermalParams; ++p) check_finite(x[p], field + "." + thermal_param_names()[p]);
  json j = detail::errors_json(thermal_errors(x));
  if (with_delay)
    j["timing"] = {{"accel_delay_us", detail::user_number(x[kThermalDelayIndex], units::to_us, units::us)}};
  return j;
}

// {name: x} over the 31 parameters; NaN as null.
json by_name(const ThermalVector& x) {
  json j = json::object();
  for (int p = 0; p < kNumThermalParams; ++p) j[thermal_param_names()[p]] = number_or_null(x[p]);
  return j;
}

// --- reading ---

const json& member(const json& obj, const std::string& where, const char* key) {
  const auto it = obj.find(key);
  if (it == obj.end()) fail(where + key, "missing");
  return *it;
}

const json& object(const json& obj, const std::string& where, const char* key) {
  const json& j = member(obj, where, key);
  if (!j.is_object()) fail(where + key, "expected an object");
  return j;
}

const json& array(const json& obj, const std::string& where, const char* key) {
  const json& j = member(obj, where, key);
  if (!j.is_array()) fail(where + key, "expected an array");
  return j;
}

double number(const json& j, const std::string& field, bool null_is_nan = false) {
  if (null_is_nan && j.is_null()) return kNaN;
  if (!j.is_number()) fail(field, null_is_nan ? "expected a number or null" : "expected a number");
  return j.get<double>();  // finite: the parser refuses overflow
}

double number(const json& obj, const std::string& where, const char* key, bool null_is_nan = false) {
  return number(member(obj, where, key), where + key, null_is_nan);
}

std::string text(const json& obj, const std::string& where, const char* key) {
  const json& j = member(obj, where, key);
  if (!j.is_string()) fail(where + key, "expected a string");
  return j.get<std::string>();
}

void only(const json& obj, const std::string& where, std::initializer_list<const char*> keys) {
  for (const auto& item : obj.items()) {
    bool known = false;
    for (const char* k : keys) known = known || item.key() == k;
    if (!known) fail(where + item.key(), "unknown field");
  }
}

// {name: value} with each of the 31 names once; `read` turns a value into
// the double (it names the field in its errors).
template <class Read>
ThermalVector read_by_name(const json& obj, const std::string& where, Read read) {
  if (!obj.is_object()) fail(where, "expected an object");
  for (const auto& item : obj.items()) {
    bool known = false;
    for (const char* n : thermal_param_names()) known = known || item.key() == n;
    if (!known) fail(where + "." + item.key(), "unknown parameter");
  }
  ThermalVector x;
  for (int p = 0; p < kNumThermalParams; ++p) {
    const char* name = thermal_param_names()[p];
    const auto it = obj.find(name);
    if (it == obj.end()) fail(where + "." + name, "missing");
    x[p] = read(*it, where + "." + name);
  }
  return x;
}

ThermalVector read_z(const json& obj, const std::string& where, const char* key) {
  return read_by_name(member(obj, where, key), where + key,
                      [](const json& v, const std::string& f) { return number(v, f, true); });
}

ThermalVector read_errors(const json& obj, const std::string& where, const char* key, bool is_sigma) {
  const json& j = object(obj, where, key);
  only(j, where + key + ".", {"gyro", "accel", "outer_lever_arm_mm", "timing"});
  try {
    return thermal_vector(detail::errors_from_json(j, where + key + ".", is_sigma));
  } catch (const ParamsError& e) {
    throw ThermalFileError(e.what());
  }
}

int session_index(const std::map<std::string, int>& ids, const json& obj, const std::string& where,
                  const char* key) {
  const std::string id = text(obj, where, key);
  const auto it = ids.find(id);
  if (it == ids.end()) fail(where + key, "no session \"" + id + "\" in sessions");
  return it->second;
}

ThermalDirection direction(const json& obj, const std::string& where) {
  const std::string name = text(obj, where, "direction");
  for (ThermalDirection d : {ThermalDirection::Unknown, ThermalDirection::Heating, ThermalDirection::Cooling})
    if (name == thermal_direction_name(d)) return d;
  fail(where + "direction", "\"" + name + "\" is not heating, cooling or unknown");
}

}  // namespace

std::string thermal_to_json(const ThermalFit& fit) {
  const ThermalModel& m = fit.model;
  const bool delay = m.order[kThermalDelayIndex] > 0;
  check_finite(m.coefficients.reference_c, "reference_c");
  check_finite(m.min_c, "temperature_range_c[0]");
  check_finite(m.max_c, "temperature_range_c[1]");
  json j = {{"format", kFormat},
            {"reference_c", m.coefficients.reference_c},
            {"temperature_range_c", {m.min_c, m.max_c}}};
  json sessions = json::array();
  for (std::size_t i = 0; i < fit.sessions.size(); ++i) {
    const ThermalFitSession& s = fit.sessions[i];
    check_finite(s.temperature_c, "sessions[" + std::to_string(i) + "].temperature_c");
    sessions.push_back({{"id", s.id},
                        {"temperature_c", s.temperature_c},
                        {"rate_c_per_h", number_or_null(s.rate_c_per_h)},
                        {"direction", thermal_direction_name(s.direction)},
                        {"residual_z", by_name(s.residual_z)}});
  }
  j["sessions"] = sessions;
  j["at_reference"] = errors_object(thermal_vector(m.at_reference), delay, "at_reference");
  j["per_c"] = errors_object(thermal_vector(m.coefficients.per_c), delay, "per_c");
  j["per_c2"] = errors_object(thermal_vector(m.coefficients.per_c2), delay, "per_c2");
  j["sigma"] = {
      {"at_reference", errors_object(thermal_vector(m.sigma_at_reference), delay, "sigma.at_reference")},
      {"per_c", errors_object(thermal_vector(m.sigma_per_c), delay, "sigma.per_c")},
      {"per_c2", errors_object(thermal_vector(m.sigma_per_c2), delay, "sigma.per_c2")}};
  json order = json::object(), correlation = json::object(), per_parameter = json::object();
  for (int p = 0; p < kNumThermalParams; ++p) {
    const char* name = thermal_param_names()[p];
    const Vec3& r = m.correlation[p];
    const ThermalParameterFit& f = fit.parameters[p];
    for (int k = 0; k < 3; ++k) check_finite(r[k], std::string("correlation.") + name);
    check_finite(f.chi2, std::string("fit.") + name + ".chi2");
    order[name] = m.order[p];
    correlation[name] = {r[0], r[1], r[2]};
    per_parameter[name] = {{"chi2", f.chi2}, {"dof", f.dof}, {"quadratic_z", number_or_null(f.quadratic_z)}};
  }
  j["order"] = order;
  j["correlation"] = correlation;
  j["fit"] = per_parameter;
  json outliers = json::array();
  for (const ThermalOutlier& o : fit.outliers)
    outliers.push_back({{"session", fit.sessions.at(o.session).id},
                        {"parameter", thermal_param_names()[o.parameter]},
                        {"z", o.z}});
  j["outliers"] = outliers;
  json pairs = json::array();
  for (std::size_t i = 0; i < fit.hysteresis.size(); ++i) {
    const ThermalHysteresis& h = fit.hysteresis[i];
    pairs.push_back({{"heating", fit.sessions.at(h.heating).id},
                     {"cooling", fit.sessions.at(h.cooling).id},
                     {"difference", errors_object(h.difference, delay,
                                                  "hysteresis.pairs[" + std::to_string(i) + "].difference")},
                     {"z", by_name(h.z)}});
  }
  check_finite(fit.hysteresis_tolerance_c, "hysteresis.tolerance_c");
  j["hysteresis"] = {{"tolerance_c", fit.hysteresis_tolerance_c}, {"pairs", pairs}};
  return j.dump(2) + "\n";
}

ThermalFit thermal_from_json(const std::string& text_in) {
  json j;
  try {
    j = json::parse(text_in);
  } catch (const json::exception& e) {  // syntax errors, and overflow such as 1e999
    throw ThermalFileError(std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw ThermalFileError("top level: expected an object");
  const auto fmt = j.find("format");
  if (fmt == j.end() || !fmt->is_string())
    throw ThermalFileError(std::string("format: missing (expected \"") + kFormat + "\")");
  if (*fmt != kFormat)
    throw ThermalFileError("format: unknown format \"" + fmt->get<std::string>() + "\" (expected \"" +
                           kFormat + "\")");
  ThermalFit fit;
  ThermalModel& m = fit.model;
  m.coefficients.reference_c = number(j, "", "reference_c");
  const json& range = array(j, "", "temperature_range_c");
  if (range.size() != 2) fail("temperature_range_c", "expected [lo, hi]");
  m.min_c = number(range[0], "temperature_range_c[0]");
  m.max_c = number(range[1], "temperature_range_c[1]");
  if (m.min_c > m.max_c) fail("temperature_range_c", "lo is above hi");

  std::map<std::string, int> ids;
  const json& sessions = array(j, "", "sessions");
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    const std::string where = "sessions[" + std::to_string(i) + "].";
    const json& s = sessions[i];
    if (!s.is_object()) fail(where.substr(0, where.size() - 1), "expected an object");
    only(s, where, {"id", "temperature_c", "rate_c_per_h", "direction", "residual_z"});
    ThermalFitSession out;
    out.id = text(s, where, "id");
    if (!ids.emplace(out.id, static_cast<int>(i)).second)
      fail(where + "id", "\"" + out.id + "\" is given twice");
    out.temperature_c = number(s, where, "temperature_c");
    out.rate_c_per_h = number(s, where, "rate_c_per_h", true);
    out.direction = direction(s, where);
    out.residual_z = read_z(s, where, "residual_z");
    fit.sessions.push_back(std::move(out));
  }

  m.at_reference = thermal_errors(read_errors(j, "", "at_reference", false));
  m.coefficients.per_c = thermal_errors(read_errors(j, "", "per_c", false));
  m.coefficients.per_c2 = thermal_errors(read_errors(j, "", "per_c2", false));
  const json& sigma = object(j, "", "sigma");
  only(sigma, "sigma.", {"at_reference", "per_c", "per_c2"});
  m.sigma_at_reference = thermal_errors(read_errors(sigma, "sigma.", "at_reference", true));
  m.sigma_per_c = thermal_errors(read_errors(sigma, "sigma.", "per_c", true));
  m.sigma_per_c2 = thermal_errors(read_errors(sigma, "sigma.", "per_c2", true));

  const ThermalVector order =
      read_by_name(member(j, "", "order"), "order", [](const json& v, const std::string& f) {
        if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 2)
          fail(f, "expected 0, 1 or 2");
        return static_cast<double>(v.get<long long>());
      });
  for (int p = 0; p < kNumThermalParams; ++p) m.order[p] = static_cast<int>(order[p]);
  for (int k = 0; k < 3; ++k) {
    const ThermalVector r =
        read_by_name(member(j, "", "correlation"), "correlation", [k](const json& v, const std::string& f) {
          if (!v.is_array() || v.size() != 3) fail(f, "expected an array of 3 numbers");
          const double x = number(v[k], f + "[" + std::to_string(k) + "]");
          if (std::abs(x) > 1.0) fail(f + "[" + std::to_string(k) + "]", "a correlation lies within -1..1");
          return x;
        });
    for (int p = 0; p < kNumThermalParams; ++p) m.correlation[p][k] = r[p];
  }
  const json& per_parameter = member(j, "", "fit");
  const auto fit_field = [&](const char* key, bool null_is_nan, bool integer) {
    return read_by_name(per_parameter, "fit", [=](const json& v, const std::string& f) {
      if (!v.is_object()) fail(f, "expected an object");
      only(v, f + ".", {"chi2", "dof", "quadratic_z"});
      const json& x = member(v, f + ".", key);
      if (integer && (!x.is_number_integer() || x.get<long long>() < 0 || x.get<long long>() > 1000000))
        fail(f + "." + key, "expected a count");
      const double value = number(x, f + "." + key, null_is_nan);
      if (!null_is_nan && value < 0.0) fail(f + "." + key, "cannot be negative");
      return value;
    });
  };
  const ThermalVector chi2 = fit_field("chi2", false, false), dof = fit_field("dof", false, true),
                      quadratic_z = fit_field("quadratic_z", true, false);
  for (int p = 0; p < kNumThermalParams; ++p)
    fit.parameters[p] = {chi2[p], static_cast<int>(dof[p]), quadratic_z[p]};

  const json& outliers = array(j, "", "outliers");
  for (std::size_t i = 0; i < outliers.size(); ++i) {
    const std::string where = "outliers[" + std::to_string(i) + "].";
    const json& o = outliers[i];
    if (!o.is_object()) fail(where.substr(0, where.size() - 1), "expected an object");
    only(o, where, {"session", "parameter", "z"});
    ThermalOutlier out;
    out.session = session_index(ids, o, where, "session");
    const std::string name = text(o, where, "parameter");
    out.parameter = -1;
    for (int p = 0; p < kNumThermalParams; ++p)
      if (name == thermal_param_names()[p]) out.parameter = p;
    if (out.parameter < 0) fail(where + "parameter", "unknown parameter \"" + name + "\"");
    out.z = number(o, where, "z");
    fit.outliers.push_back(out);
  }
  const json& hysteresis = object(j, "", "hysteresis");
  only(hysteresis, "hysteresis.", {"tolerance_c", "pairs"});
  fit.hysteresis_tolerance_c = number(hysteresis, "hysteresis.", "tolerance_c");
  if (fit.hysteresis_tolerance_c < 0.0) fail("hysteresis.tolerance_c", "cannot be negative");
  const json& pairs = array(hysteresis, "hysteresis.", "pairs");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::string where = "hysteresis.pairs[" + std::to_string(i) + "].";
    const json& h = pairs[i];
    if (!h.is_object()) fail(where.substr(0, where.size() - 1), "expected an object");
    only(h, where, {"heating", "cooling", "difference", "z"});
    ThermalHysteresis out;
    out.heating = session_index(ids, h, where, "heating");
    out.cooling = session_index(ids, h, where, "cooling");
    out.difference = read_errors(h, where, "difference", false);
    out.z = read_z(h, where, "z");
    fit.hysteresis.push_back(out);
  }
  return fit;
}

ThermalFit load_thermal(const std::string& filename) {
  return load_document<ThermalFileError>(filename, thermal_from_json);
}

void save_thermal(const ThermalFit& fit, const std::string& filename) {
  const std::string text =
      thermal_to_json(fit);  // before truncating: a refused fit leaves the file as it was
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw ThermalFileError(filename + ": cannot write");
}

}  // namespace rinscal
