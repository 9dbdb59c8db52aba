#include "rinscal/io/document/settings_file.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "../decimal.h"
#include "rinscal/io/document/document_file.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/math/units.h"

namespace rinscal {
namespace {

using json = nlohmann::ordered_json;  // errors follow the file's order, and the output reads in a fixed one
using Convert = double (*)(double);

constexpr const char* kFormat = "rinscal-settings/1";

double same(double x) { return x; }

struct Unit {
  const char* name;  // for messages
  Convert to_user, from_user;
};
constexpr Unit kDegSqrtH{"deg/sqrt(h)", units::to_deg_per_sqrt_h, units::deg_per_sqrt_h};
// ug/sqrt(Hz) and ug share their factor (units.h).
constexpr Unit kUgSqrtHz{"ug/sqrt(Hz)", units::to_ug, units::ug_per_sqrt_hz};
constexpr Unit kArcsec{"arcsec", units::to_arcsec, units::arcsec};
constexpr Unit kMps{"m/s", same, same};
constexpr Unit kM{"m", same, same};
constexpr Unit kHz{"Hz", same, same};
constexpr Unit kDphSqrtH{"deg/h/sqrt(h)", units::to_deg_per_h_per_sqrt_h, units::deg_per_h_per_sqrt_h};
constexpr Unit kUgSqrtH{"ug/sqrt(h)", units::to_ug_per_sqrt_h, units::ug_per_sqrt_h};

// A number of the format: where it lives in FilterSettings, its unit, and
// whether 0 is allowed (noise: none; rates and measurement sigmas must be
// positive, a zero measurement sigma would make the reference exact).
struct Field {
  const char* key;
  double FilterSettings::*member;
  Unit unit;
  bool positive;
  bool LoadedSettings::*given = nullptr;
};

constexpr Field kNoise[] = {
    {"gyro_arw_deg_sqrt_h", &FilterSettings::gyro_arw_rad_sqrt_s, kDegSqrtH, false,
     &LoadedSettings::sets_gyro_arw},
    {"accel_vrw_ug_sqrt_hz", &FilterSettings::accel_vrw_m_s_sqrt_s, kUgSqrtHz, false,
     &LoadedSettings::sets_accel_vrw},
    {"gyro_quantum_arcsec", &FilterSettings::gyro_quantum_rad, kArcsec, false,
     &LoadedSettings::sets_gyro_quantum},
    {"accel_quantum_m_s", &FilterSettings::accel_quantum_m_s, kMps, false,
     &LoadedSettings::sets_accel_quantum},
    {"gyro_bias_drift_dph_sqrt_h", &FilterSettings::gyro_bias_drift_rad_s_sqrt_s, kDphSqrtH, false},
    {"accel_bias_drift_ug_sqrt_h", &FilterSettings::accel_bias_drift_m_s2_sqrt_s, kUgSqrtH, false},
};
constexpr Field kMeasurement[] = {
    {"rate_hz", &FilterSettings::measurement_rate_hz, kHz, true},
    {"velocity_sigma_m_s", &FilterSettings::meas_velocity_sigma_m_s, kMps, true},
    {"position_sigma_m", &FilterSettings::meas_position_sigma_m, kM, true},
};
constexpr Field kCovarianceRate{"covariance_rate_hz", &FilterSettings::filter_rate_hz, kHz, true};

[[noreturn]] void fail(const std::string& field, const std::string& why) {
  throw SettingsError(field + ": " + why);
}

template <std::size_t N>
std::string key_list(const Field (&fields)[N]) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i)
    s += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(fields[i].key);
  return s;
}

void read_number(const json& v, const std::string& field, const Field& f, LoadedSettings& out) {
  const double x = v.is_number() ? v.get<double>() : NAN;
  const double si = f.unit.from_user(x);
  if (!std::isfinite(si) || !(f.positive ? x > 0.0 : x >= 0.0))
    fail(field, std::string("expected a number ") + (f.positive ? "> 0" : ">= 0") + " (" + f.unit.name + ")");
  out.settings.filter.*f.member = si;
  if (f.given) out.*f.given = true;
}

template <std::size_t N>
void read_section(const json& j, const std::string& name, const Field (&fields)[N], LoadedSettings& out) {
  if (!j.is_object()) fail(name, "expected an object");
  for (const auto& [key, value] : j.items()) {
    const Field* f = nullptr;
    for (const Field& candidate : fields)
      if (key == candidate.key) f = &candidate;
    if (!f) fail(name + "." + key, "unknown field (expected " + key_list(fields) + ")");
    read_number(value, name + "." + key, *f, out);
  }
}

// `patch` over `base`: objects field by field, anything else replaced. Not
// json::merge_patch, whose null deletes the field (here it is a wrong value).
void overlay(json& base, const json& patch) {
  if (!base.is_object() || !patch.is_object()) {
    base = patch;
    return;
  }
  for (const auto& [key, value] : patch.items()) overlay(base[key], value);
}

// The file's prior_sigma over the base's, checked by the rinscal-params/1
// reader as the "sigma" of a parameter set: its messages name the field
// "sigma.gyro.bias_dph..." and so become "prior_sigma.gyro.bias_dph...".
ImuErrors read_prior_sigma(const json& patch, const ImuErrors& base) {
  if (!patch.is_object()) fail("prior_sigma", "expected an object");
  try {
    json set = json::parse(params_to_json({ImuErrors{}, base}));
    overlay(set["sigma"], patch);
    return *params_from_json(set.dump()).sigma;
  } catch (const ParamsError& e) {
    throw SettingsError(std::string("prior_") + e.what());
  }
}

// "model": which effects beyond the paper's 39 states the filter estimates.
void read_model(const json& v, FilterSettings& f) {
  if (!v.is_object()) fail("model", "expected an object");
  for (const auto& [key, value] : v.items()) {
    if (key != "accel_delay" && key != "bias_drift" && key != "bias_temperature")
      fail("model." + key, "unknown field (expected accel_delay, bias_drift or bias_temperature)");
    if (value != "estimate" && value != "off") fail("model." + key, "expected \"estimate\" or \"off\"");
    (key == "accel_delay"  ? f.estimate_accel_delay
     : key == "bias_drift" ? f.estimate_bias_drift
                           : f.estimate_bias_temperature) = value == "estimate";
  }
}

Scheme read_scheme(const json& v) {
  if (v == "backtracking") return Scheme::Backtracking;
  if (v == "traditional") return Scheme::Traditional;
  fail("scheme", "expected \"backtracking\" or \"traditional\"");
}

int read_rounds(const json& v) {
  if (!v.is_number_integer() || v.get<std::int64_t>() < 1 ||
      v.get<std::int64_t>() > std::numeric_limits<int>::max())
    fail("rounds", "expected an integer >= 1");
  return static_cast<int>(v.get<std::int64_t>());
}

// The field a parse error is in, e.g. the one whose number overflows a
// double (1e999; JSON has no other non-finite numbers): the keys of the
// objects open when the parser stopped.
class ErrorField : public nlohmann::json_sax<json> {
 public:
  std::string path() const {
    std::string p;
    for (const std::string& k : keys_)
      if (!k.empty()) p += (p.empty() ? "" : ".") + k;
    return p;
  }
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return open(); }
  bool key(string_t& k) override {
    keys_.back() = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(); }  // an array's elements keep its field name
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const json::exception&) override { return false; }

 private:
  std::vector<std::string> keys_;
  bool open() {
    keys_.emplace_back();
    return true;
  }
  bool close() {
    keys_.pop_back();
    return true;
  }
};

LoadedSettings parse(const std::string& text, CalibrationSettings base) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors, and overflow such as 1e999
    ErrorField field;
    json::sax_parse(text, &field);
    const std::string path = field.path();
    throw SettingsError((path.empty() ? "" : path + ": ") + "not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw SettingsError("expected a JSON object");
  if (!j.contains("format") || j["format"] != kFormat)
    throw SettingsError(std::string("format: expected \"") + kFormat + "\"");
  LoadedSettings out;
  out.settings = std::move(base);
  for (const auto& [key, value] : j.items()) {
    if (key == "format") continue;
    if (key == "noise")
      read_section(value, key, kNoise, out);
    else if (key == "prior_sigma")
      out.settings.filter.prior_sigma = read_prior_sigma(value, out.settings.filter.prior_sigma);
    else if (key == "measurement")
      read_section(value, key, kMeasurement, out);
    else if (key == kCovarianceRate.key)
      read_number(value, key, kCovarianceRate, out);
    else if (key == "model")
      read_model(value, out.settings.filter);
    else if (key == "scheme")
      out.settings.scheme = read_scheme(value);
    else if (key == "rounds")
      out.settings.rounds = read_rounds(value);
    else
      fail(key,
           "unknown field (expected format, noise, prior_sigma, measurement, covariance_rate_hz, model, "
           "scheme "
           "or rounds)");
  }
  return out;
}

// The shortest decimal in user units that maps back to the SI value (as in rinscal-params/1).
json user_number(const FilterSettings& s, const Field& f, const std::string& field) {
  const double si = s.*f.member;
  // JSON has no NaN or infinity (nlohmann would write null): refuse rather than write an unreadable file.
  if (!std::isfinite(si)) fail(field, "cannot write a non-finite value");
  const std::string text = detail::user_decimal(si, f.unit.to_user, f.unit.from_user);
  double x = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), x);  // not stod: the user's locale may use a comma
  return x;
}

template <std::size_t N>
json section_json(const FilterSettings& s, const std::string& name, const Field (&fields)[N]) {
  json j = json::object();
  for (const Field& f : fields) j[f.key] = user_number(s, f, name + "." + f.key);
  return j;
}

}  // namespace

LoadedSettings parse_settings(const std::string& text, const std::string& source_name,
                              CalibrationSettings base) {
  try {
    return parse(text, std::move(base));
  } catch (const SettingsError& e) {
    throw SettingsError(source_name + ": " + e.what());
  }
}

LoadedSettings load_settings(const std::string& filename, CalibrationSettings base) {
  std::string text;
  if (const char* why = read_document(filename, text)) throw SettingsError(filename + ": " + why);
  return parse_settings(text, filename, std::move(base));
}

std::string settings_file_json(const CalibrationSettings& settings) {
  const FilterSettings& f = settings.filter;
  json prior;
  try {
    prior = json::parse(params_to_json({f.prior_sigma, std::nullopt}));
  } catch (
      const ParamsError& e) {  // names the parameter, e.g. "gyro.bias.x: cannot write a non-finite value"
    fail("prior_sigma", e.what());
  }
  prior.erase("format");
  json j = json::object();
  j["format"] = kFormat;
  j["noise"] = section_json(f, "noise", kNoise);
  j["prior_sigma"] = prior;
  j["measurement"] = section_json(f, "measurement", kMeasurement);
  j[kCovarianceRate.key] = user_number(f, kCovarianceRate, kCovarianceRate.key);
  j["model"] = {{"accel_delay", f.estimate_accel_delay ? "estimate" : "off"},
                {"bias_drift", f.estimate_bias_drift ? "estimate" : "off"},
                {"bias_temperature", f.estimate_bias_temperature ? "estimate" : "off"}};
  j["scheme"] = settings.scheme == Scheme::Backtracking ? "backtracking" : "traditional";
  j["rounds"] = settings.rounds;
  return j.dump(2) + "\n";
}

}  // namespace rinscal
