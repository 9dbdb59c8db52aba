#include "rinscal/calibration/acceptance.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <type_traits>

#include "../io/decimal.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/io/document/document_file.h"
#include "rinscal/io/document/embedded.h"
#include "rinscal/io/document/noise_file.h"
#include "rinscal/math/units.h"

namespace rinscal {
namespace {

using json = nlohmann::ordered_json;  // keeps the order of the file, and writes in a readable one
using Convert = double (*)(double);

constexpr const char* kFormat = "rinscal-limits/1";

struct GroupInfo {
  const char* key;
  const char* title;
  Convert to_user, from_user;  // the unit helpers of units.h
};
// By ParamGroup, in its declaration order.
constexpr GroupInfo kGroups[kNumParamGroups] = {
    {"gyro_scale", "Gyro scale factor", units::to_ppm, units::ppm},
    {"gyro_misalignment", "Gyro misalignment", units::to_arcsec, units::arcsec},
    {"gyro_bias", "Gyro bias", units::to_deg_per_h, units::deg_per_h},
    {"accel_scale", "Accelerometer scale factor", units::to_ppm, units::ppm},
    {"accel_misalignment", "Accelerometer misalignment", units::to_arcsec, units::arcsec},
    {"accel_quadratic", "Accelerometer quadratic term", units::to_ug_per_g2, units::ug_per_g2},
    {"inner_lever_arm", "Inner lever arm", units::to_mm, units::mm},
    {"accel_bias", "Accelerometer bias", units::to_ug, units::ug},
    {"outer_lever_arm", "Outer lever arm", units::to_mm, units::mm},
};

const GroupInfo& info(ParamGroup g) { return kGroups[static_cast<int>(g)]; }

// A limit object {"unit"?, "max_sigma"?, "max_change"?} in user units, to SI.
ParamLimit read_limit(const json& j, const std::string& where, ParamGroup group) {
  if (!j.is_object()) throw LimitsError(where + ": expected an object");
  const ParamUnit unit = param_group_unit(group);
  ParamLimit limit;
  for (const auto& [key, value] : j.items()) {
    const std::string field = where + "." + key;
    if (key == "unit") {
      if (!value.is_string() || value.get<std::string>() != unit.unit)
        throw LimitsError(field + ": expected \"" + unit.unit + "\"");
    } else if (key == "max_sigma" || key == "max_change") {
      if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0.0)
        throw LimitsError(field + ": expected a number >= 0 (" + unit.unit + ")");
      (key == "max_sigma" ? limit.max_sigma : limit.max_change) = info(group).from_user(value.get<double>());
    } else {
      throw LimitsError(field + ": unknown field (expected unit, max_sigma or max_change)");
    }
  }
  return limit;
}

// The shortest decimal in user units that maps back to the SI value (as in rinscal-params/1).
double user_number(double si, ParamGroup g) {
  const std::string text = detail::user_decimal(si, info(g).to_user, info(g).from_user);
  double x = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), x);
  return x;
}

std::string reason_number(double si, ParamGroup g) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", info(g).to_user(si));
  return buf;
}

json optional_json(const std::optional<double>& si, ParamGroup g) {
  return si ? json(user_number(*si, g)) : json(nullptr);
}

}  // namespace

const char* param_group_key(ParamGroup group) { return info(group).key; }
const char* param_group_title(ParamGroup group) { return info(group).title; }

ParamUnit param_group_unit(ParamGroup group) {
  for (const ParamUnit& u : calib_param_units())
    if (u.group == group) return u;
  return {group, "", 1.0};  // unreachable: every group has parameters
}

ParamLimit AcceptanceLimits::limit_for(int i) const {
  ParamLimit limit = groups[group_of_parameter(i)];
  const auto it = parameters.find(i);
  if (it != parameters.end()) {
    if (it->second.max_sigma) limit.max_sigma = it->second.max_sigma;
    if (it->second.max_change) limit.max_change = it->second.max_change;
  }
  return limit;
}

int group_of_parameter(int i) { return static_cast<int>(calib_param_units()[i].group); }

AcceptanceLimits limits_from_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors, and overflow such as 1e999
    throw LimitsError(std::string("invalid JSON: ") + e.what());
  }
  if (!j.is_object()) throw LimitsError("expected a JSON object");
  if (!j.contains("format") || j["format"] != kFormat)
    throw LimitsError(std::string("format: expected \"") + kFormat + "\"");
  AcceptanceLimits limits;
  for (const auto& [key, value] : j.items()) {
    if (key == "format") continue;
    if (key == "name") {
      if (!value.is_string()) throw LimitsError("name: expected a string");
      limits.name = value.get<std::string>();
    } else if (key == "groups") {
      if (!value.is_object()) throw LimitsError("groups: expected an object");
      for (const auto& [gkey, gvalue] : value.items()) {
        int g = 0;
        while (g < kNumParamGroups && gkey != kGroups[g].key) ++g;
        if (g == kNumParamGroups) {
          std::string known;
          for (const GroupInfo& k : kGroups) known += std::string(known.empty() ? "" : ", ") + k.key;
          throw LimitsError("groups." + gkey + ": unknown group (expected one of " + known + ")");
        }
        limits.groups[g] = read_limit(gvalue, "groups." + gkey, static_cast<ParamGroup>(g));
      }
    } else if (key == "parameters") {
      if (!value.is_object()) throw LimitsError("parameters: expected an object");
      for (const auto& [pkey, pvalue] : value.items()) {
        int i = 0;
        while (i < kNumCalibParams && pkey != calib_param_names()[i]) ++i;
        if (i == kNumCalibParams)
          throw LimitsError("parameters." + pkey + ": unknown parameter (names as in gyro.bias.x)");
        limits.parameters[i] = read_limit(pvalue, "parameters." + pkey, calib_param_units()[i].group);
      }
    } else if (key == "max_drift_nmi_per_h") {
      if (!value.is_number() || !std::isfinite(value.get<double>()) || !(value.get<double>() > 0.0))
        throw LimitsError(key + ": expected a number > 0 (nmi/h)");
      limits.max_drift_m_s = units::nmi_per_h(value.get<double>());
    } else if (key == "change_temperature_window_c") {
      if (!value.is_number() || !std::isfinite(value.get<double>()) || !(value.get<double>() > 0.0))
        throw LimitsError(key + ": expected a number > 0 (degC)");
      limits.change_temperature_window_c = value.get<double>();
    } else if (key == "guard_band_sigma") {
      if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0.0)
        throw LimitsError(key + ": expected a number >= 0 (multiples of the 1-sigma)");
      limits.guard_band_sigma = value.get<double>();
    } else if (key == "reject_overdue_certificate") {
      if (!value.is_boolean()) throw LimitsError(key + ": expected true or false");
      limits.reject_overdue_certificate = value.get<bool>();
    } else if (key != "comment") {
      throw LimitsError(key +
                        ": unknown field (expected format, name, comment, groups, parameters,"
                        " max_drift_nmi_per_h, change_temperature_window_c, guard_band_sigma or"
                        " reject_overdue_certificate)");
    }
  }
  return limits;
}

AcceptanceLimits load_limits(const std::string& filename) {
  return load_document<LimitsError>(filename, limits_from_json);
}

std::string default_limits_json() { return std::string(embedded_resource("limits/default.json")); }
AcceptanceLimits default_limits() { return limits_from_json(default_limits_json()); }

std::string limits_name(const AcceptanceLimits& limits, const std::string& filename) {
  if (!limits.name.empty()) return limits.name;
  if (!filename.empty()) return std::filesystem::path(filename).filename().string();
  return "the default limits";
}

int AcceptanceResult::failed_count() const {
  int n = 0;
  for (const ParamVerdict& v : parameters) n += !v.passed;
  return n;
}

int AcceptanceResult::guard_decided_count() const {
  int n = 0;
  for (const ParamVerdict& v : parameters) n += v.guard_decided;
  return n;
}

namespace {

// The reference the change limits use, and the sentence that says so.
std::optional<ImuErrors> change_reference(const AcceptanceLimits& limits, const ChangeReference& ref,
                                          AcceptanceResult& out) {
  char buf[240];
  const double t = ref.session_temperature_c, t_prev = ref.previous_temperature_c;
  if (ref.predicted) {
    out.change_reference = ChangeReferenceKind::Model;
    std::snprintf(buf, sizeof buf, "the thermal model at %.1f degC", t);
    out.change_reason = buf;
    return ref.predicted;
  }
  if (!ref.previous) {
    out.change_reason = "no previous set to compare";
    return std::nullopt;
  }
  const bool known = !std::isnan(t) && !std::isnan(t_prev);
  const std::optional<double>& window = limits.change_temperature_window_c;
  if (window && known && !(std::abs(t - t_prev) <= *window)) {
    std::snprintf(buf, sizeof buf,
                  "no earlier session within %g degC: change limit not applied (the previous accepted set at "
                  "%.1f degC, this session at %.1f degC)",
                  *window, t_prev, t);
    out.change_reason = buf;
    return std::nullopt;
  }
  out.change_reference = ChangeReferenceKind::Previous;
  if (known)
    std::snprintf(buf, sizeof buf, "the previous accepted set at %.1f degC (this session at %.1f degC)",
                  t_prev, t);
  else
    std::snprintf(buf, sizeof buf, "the previous accepted set%s",
                  window ? " (temperature not recorded for both sessions: compared regardless)" : "");
  out.change_reason = buf;
  return ref.previous;
}

}  // namespace

AcceptanceResult evaluate_acceptance(const AcceptanceLimits& limits, const ParameterSet& result,
                                     const std::optional<ImuErrors>& previous) {
  ChangeReference ref;
  ref.previous = previous;
  return evaluate_acceptance(limits, result, ref);
}

AcceptanceResult evaluate_acceptance(const AcceptanceLimits& limits, const ParameterSet& result,
                                     const ChangeReference& reference) {
  AcceptanceResult out;
  out.guard_band_sigma = limits.guard_band_sigma;
  const std::optional<ImuErrors> previous = change_reference(limits, reference, out);
  out.has_previous = previous.has_value();
  const CalibVector est = result.value.to_vector();
  const CalibVector sig = result.sigma ? result.sigma->to_vector() : CalibVector::Constant(NAN);
  const CalibVector prev = previous ? previous->to_vector() : CalibVector::Zero();
  for (int i = 0; i < kNumCalibParams; ++i) {
    const ParamGroup g = calib_param_units()[i].group;
    const std::string unit = calib_param_units()[i].unit;
    ParamVerdict& v = out.parameters[i];
    v.estimate = est[i];
    v.sigma = sig[i];
    v.limit = limits.limit_for(i);
    if (previous) {
      v.previous = prev[i];
      v.change = est[i] - prev[i];
    }
    std::string failures, notes;
    auto add = [](std::string& to, const std::string& what) { to += (to.empty() ? "" : "; ") + what; };
    v.sigma_failed = v.limit.max_sigma && !(v.sigma <= *v.limit.max_sigma);  // a NaN sigma fails
    if (v.sigma_failed)
      add(failures,
          "1-sigma " + reason_number(v.sigma, g) + " > " + reason_number(*v.limit.max_sigma, g) + " " + unit);
    if (v.limit.max_change) {
      if (!v.change) {
        add(notes, out.change_reason);
      } else {
        const double k = limits.guard_band_sigma;
        // Without a guard band the sigma takes no part, not even a NaN one.
        if (k > 0.0) v.guard = k * v.sigma;
        const bool exceeds = !(std::abs(*v.change) <= *v.limit.max_change);
        v.change_failed = exceeds || !(std::abs(*v.change) + v.guard.value_or(0.0) <= *v.limit.max_change);
        if (exceeds) {
          add(failures, "change " + reason_number(*v.change, g) + " exceeds " +
                            reason_number(*v.limit.max_change, g) + " " + unit);
        } else if (v.change_failed) {
          char guard[64];
          std::snprintf(guard, sizeof guard, " + %g x 1-sigma ", k);
          // A guard band cannot be met without the sigma it is made of.
          add(failures, std::isnan(v.sigma)
                            ? "change " + reason_number(*v.change, g) + " " + unit +
                                  " within its limit, but no 1-sigma for the guard band"
                            : "|change| " + reason_number(std::abs(*v.change), g) + guard +
                                  reason_number(v.sigma, g) + " = " +
                                  reason_number(std::abs(*v.change) + *v.guard, g) + " exceeds " +
                                  reason_number(*v.limit.max_change, g) + " " + unit + " (guard band)");
          v.guard_decided = !v.sigma_failed;
        }
      }
    }
    v.passed = failures.empty();
    v.reason = v.passed ? (notes.empty() ? "ok" : "ok (" + notes + ")") : failures;
    out.passed = out.passed && v.passed;
  }
  return out;
}

void judge_certificate(AcceptanceResult& a, const AcceptanceLimits& limits, const StationRecord& station,
                       const std::string& session_date) {
  CertificateVerdict& c = a.certificate;
  c.judged = true;
  c.number = station.certificate.number;
  c.due = station.certificate.due;
  c.session_date = session_date;
  c.state = certificate_state(station, session_date);
  c.rejects = c.state != CertificateState::Valid && limits.reject_overdue_certificate;
  c.reason = "certificate " + c.number + " " + certificate_state_text(station, session_date);
  if (c.state != CertificateState::Valid)
    c.reason += c.rejects ? ": rejected (reject_overdue_certificate)"
                          : ": flagged, not rejected (reject_overdue_certificate is false)";
  if (c.rejects) a.passed = false;
}

DriftVerdict evaluate_drift(const AcceptanceLimits& limits, double drift_m_s) {
  DriftVerdict v;
  v.limit_m_s = limits.max_drift_m_s;
  if (!v.limit_m_s) {
    v.reason = "no drift limit";
    return v;
  }
  v.passed = drift_m_s <= *v.limit_m_s;  // a NaN drift fails
  char buf[96];
  std::snprintf(buf, sizeof buf, "drift %.3g %s %.3g nmi/h", units::to_nmi_per_h(drift_m_s),
                v.passed ? "<=" : ">", units::to_nmi_per_h(*v.limit_m_s));
  v.reason = buf;
  return v;
}

namespace {

json model_check_json(const ModelCheck& c) {
  json j = {
      {"made", c.made},
      {"passed", c.passed},
      {"reason", c.reason},
  };
  if (c.delay_tested)
    j["accel_delay"] = {{"delay_us", units::to_us(c.delay_s)}, {"z", c.delay_z}, {"bound_z", kMaxDelayZ}};
  if (c.drift_tested) {
    json z = json::array();
    for (double v : c.drift_z) z.push_back(v);
    j["bias_drift"] = {
        {"z", z}, {"chi2", c.drift_chi2}, {"bound_chi2", kMaxDriftChi2}, {"found", c.drift_found}};
  }
  return j;
}

// A stored document's member, or `otherwise` where it is missing or of
// another type (an archive's record is read as far as it goes).
template <class T>
T member(const json& j, const char* key, T otherwise) {
  const auto it = j.find(key);
  if (it == j.end()) return otherwise;
  if constexpr (std::is_same_v<T, bool>)
    return it->is_boolean() ? it->get<bool>() : otherwise;
  else if constexpr (std::is_same_v<T, double>)
    return it->is_number() ? it->get<double>() : otherwise;
  else
    return it->is_string() ? it->get<std::string>() : otherwise;
}

// A check that was recorded is taken as failed unless it says it passed.
ModelCheck model_check_from_json(const json& j) {
  ModelCheck c;
  c.made = member(j, "made", true);
  c.passed = member(j, "passed", false);
  c.reason = member(j, "reason", std::string());
  const auto delay = j.find("accel_delay");
  if (delay != j.end() && delay->is_object()) {
    c.delay_tested = true;
    c.delay_s = units::us(member(*delay, "delay_us", 0.0));
    c.delay_z = member(*delay, "z", 0.0);
  }
  const auto drift = j.find("bias_drift");
  if (drift != j.end() && drift->is_object()) {
    c.drift_tested = true;
    c.drift_chi2 = member(*drift, "chi2", 0.0);
    c.drift_found = member(*drift, "found", false);
    const auto z = drift->find("z");
    if (z != drift->end() && z->is_array())
      for (std::size_t k = 0; k < c.drift_z.size() && k < z->size(); ++k)
        if ((*z)[k].is_number()) c.drift_z[k] = (*z)[k].get<double>();
  }
  return c;
}

const char* const kCertificateStates[] = {"valid", "overdue", "not_yet_issued"};

json certificate_json(const CertificateVerdict& c) {
  return {{"number", c.number},
          {"due", c.due},
          {"session_date", c.session_date},
          {"state", kCertificateStates[static_cast<int>(c.state)]},
          {"valid", c.state == CertificateState::Valid},
          {"rejects", c.rejects},
          {"reason", c.reason}};
}

CertificateVerdict certificate_from_json(const json& j) {
  CertificateVerdict c;
  c.judged = true;
  c.number = member(j, "number", std::string());
  c.due = member(j, "due", std::string());
  c.session_date = member(j, "session_date", std::string());
  const std::string state = member(j, "state", std::string("valid"));
  for (int i = 0; i < 3; ++i)
    if (state == kCertificateStates[i]) c.state = static_cast<CertificateState>(i);
  c.rejects = member(j, "rejects", false);
  c.reason = member(j, "reason", std::string());
  return c;
}

}  // namespace

AcceptanceResult judge_calibration(const AcceptanceLimits& limits, const CalibrationResult& result,
                                   const std::optional<ImuErrors>& previous) {
  ChangeReference ref;
  ref.previous = previous;
  return judge_calibration(limits, result, ref);
}

AcceptanceResult judge_calibration(const AcceptanceLimits& limits, const CalibrationResult& result,
                                   ChangeReference reference) {
  if (std::isnan(reference.session_temperature_c))
    reference.session_temperature_c = result.temperature.mean_c;
  AcceptanceResult a = evaluate_acceptance(limits, {result.estimate, result.sigma}, reference);
  a.consistency_problems = result.consistency.problems;
  a.model_check = result.model_check;
  if (!a.consistency_problems.empty() || a.model_check_failed()) a.passed = false;
  return a;
}

std::string acceptance_to_json(const AcceptanceResult& a, const std::string& limits_name,
                               const NoiseReport& noise) {
  json params = json::array();
  for (int i = 0; i < kNumCalibParams; ++i) {
    const ParamVerdict& v = a.parameters[i];
    const ParamGroup g = calib_param_units()[i].group;
    params.push_back({{"name", calib_param_names()[i]},
                      {"unit", calib_param_units()[i].unit},
                      {"estimate", user_number(v.estimate, g)},
                      {"sigma", std::isfinite(v.sigma) ? json(user_number(v.sigma, g)) : json(nullptr)},
                      {"previous", optional_json(v.previous, g)},
                      {"change", optional_json(v.change, g)},
                      {"max_sigma", optional_json(v.limit.max_sigma, g)},
                      {"max_change", optional_json(v.limit.max_change, g)},
                      {"verdict", v.passed ? "pass" : "fail"},
                      {"reason", v.reason}});
    // Only with a guard band, so that documents judged without one stay as they were.
    if (a.guard_band_sigma > 0.0) {
      params.back()["guard_band"] = optional_json(v.guard, g);
      params.back()["guard_band_decided"] = v.guard_decided;
    }
  }
  json j = {{"format", "rinscal-acceptance/1"},
            {"limits", limits_name},
            {"verdict", a.passed ? "pass" : "fail"},
            {"failed", a.failed_count()},
            {"compared_with_previous", a.has_previous},
            {"change_reference",
             {{"kind", a.change_reference == ChangeReferenceKind::Model      ? "model"
                       : a.change_reference == ChangeReferenceKind::Previous ? "previous"
                                                                             : "none"},
              {"reason", a.change_reason}}},
            {"parameters", params},
            {"consistency", {{"ok", a.consistency_problems.empty()}, {"problems", a.consistency_problems}}},
            {"model_check", model_check_json(a.model_check)}};
  if (a.guard_band_sigma > 0.0) {
    json decided = json::array();
    for (int i = 0; i < kNumCalibParams; ++i)
      if (a.parameters[i].guard_decided) decided.push_back(calib_param_names()[i]);
    j["guard_band"] = {{"sigma", a.guard_band_sigma}, {"decided", decided}};
  }
  if (a.certificate.judged) j["certificate"] = certificate_json(a.certificate);
  return add_noise_report(j.dump(), noise);
}

StoredAcceptance acceptance_from_json(const std::string& text) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::runtime_error("not a JSON object");
  StoredAcceptance stored;
  stored.limits_name = member(j, "limits", std::string());
  const auto params = j.find("parameters");
  if (member(j, "compared_with_previous", false) && params != j.end() && params->is_array()) {
    CalibVector previous = CalibVector::Zero();
    for (int i = 0; i < kNumCalibParams && i < static_cast<int>(params->size()); ++i) {
      const json& p = (*params)[static_cast<std::size_t>(i)];
      const auto v = p.find("previous");
      if (v != p.end() && v->is_number()) previous[i] = v->get<double>() * calib_param_units()[i].si_per_unit;
    }
    stored.previous = ImuErrors::from_vector(previous);
  }
  const auto consistency = j.find("consistency");
  const std::optional<NoiseReport> noise = read_noise_report(text);
  if (noise && consistency != j.end() && consistency->is_object()) {
    StoredAcceptance::Noise n{*noise, {}};
    const auto problems = consistency->find("problems");
    if (problems != consistency->end() && problems->is_array())
      for (const json& p : *problems)
        if (p.is_string()) n.consistency.problems.push_back(p.get<std::string>());
    n.consistency.ok = n.consistency.problems.empty();
    stored.noise = n;
  }
  const auto check = j.find("model_check");
  if (check != j.end() && check->is_object()) stored.model_check = model_check_from_json(*check);
  const auto certificate = j.find("certificate");
  if (certificate != j.end() && certificate->is_object())
    stored.certificate = certificate_from_json(*certificate);
  return stored;
}

}  // namespace rinscal
