#pragma once
// Acceptance of a calibration result against limits (JSON "rinscal-limits/1",
// docs/formats.md): per parameter group a maximum 1-sigma and optionally a
// maximum change against the unit's previous (active) parameter set, with
// per-parameter overrides. Pure functions, SI inside; the files and the
// reasons speak the user units of calib_param_units().

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/io/document/station_file.h"
#include "rinscal/nav/imu.h"

namespace rinscal {

struct CalibrationResult;

inline constexpr int kNumParamGroups = 9;

// The group's key in a limits file: "gyro_bias", "accel_misalignment", ...
const char* param_group_key(ParamGroup group);
// The group's caption for people: "Gyro bias", "Accelerometer misalignment", ...
const char* param_group_title(ParamGroup group);
// The user unit of a group ("deg/h", "ppm", ...) and its SI factor.
ParamUnit param_group_unit(ParamGroup group);
// static_cast<int>(calib_param_units()[i].group): the group of parameter i.
int group_of_parameter(int i);

// One limit, SI. An empty optional is "no limit".
struct ParamLimit {
  std::optional<double> max_sigma;   // largest accepted 1-sigma
  std::optional<double> max_change;  // largest accepted |estimate - previous|
  bool operator==(const ParamLimit& o) const {
    return max_sigma == o.max_sigma && max_change == o.max_change;
  }
};

struct AcceptanceLimits {
  std::string name;
  std::array<ParamLimit, kNumParamGroups> groups;  // by static_cast<int>(ParamGroup)
  // Per parameter (index in state order, calib_param_names()): fields that are
  // set override the group's.
  std::map<int, ParamLimit> parameters;
  // Verification (free_navigation.h): the largest accepted radial error
  // growth (m/s SI; "max_drift_nmi_per_h" in the file). Empty: no limit.
  std::optional<double> max_drift_m_s;
  // Change limits compare like with like: against the unit's last accepted
  // session only when the two mean temperatures are within this window
  // (degC; "change_temperature_window_c" in the file). Empty: no window.
  std::optional<double> change_temperature_window_c;
  // A change limit is met only where |change| + k * sigma is within it, k
  // this guard band ("guard_band_sigma" in the file, >= 0): an estimate that
  // passes only by less than its own uncertainty does not pass. 0 is no
  // guard band. The sigma limits are not guarded (docs/formats.md).
  double guard_band_sigma = 0.0;
  // A session on a stand whose calibration certificate is not valid on the
  // session's date (overdue, or not yet issued) is always flagged; with this
  // ("reject_overdue_certificate" in the file) it is also rejected.
  bool reject_overdue_certificate = false;
  // The limit that applies to parameter i.
  ParamLimit limit_for(int i) const;
};

// Errors name the field, e.g. "groups.gyro_bias.max_sigma: expected a number >= 0";
// load_limits prefixes the file name.
class LimitsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Requires "format": "rinscal-limits/1". "groups" and "parameters" are
// optional objects; unknown groups, parameter names and fields are refused
// (a typo would otherwise silently drop a limit); a "unit", when given, must
// be the group's unit.
AcceptanceLimits limits_from_json(const std::string& text);
AcceptanceLimits load_limits(const std::string& filename);
// The shipped defaults (resources/limits/default.json, embedded).
std::string default_limits_json();
AcceptanceLimits default_limits();
// How a verdict names its limits, alike in the batch, the window and device
// sessions: their "name", else the name of the file they came from (without
// its folder; empty: none), else "the default limits".
std::string limits_name(const AcceptanceLimits& limits, const std::string& filename = {});

// What the change limits compare with. A thermal model's prediction at the
// session's temperature, when given, is the reference; else the previous
// accepted set, within limits.change_temperature_window_c of it when both
// temperatures are known (unknown on either side: compared regardless, and
// the verdict says so).
struct ChangeReference {
  std::optional<ImuErrors> previous;  // the unit's last accepted set, SI
  double previous_temperature_c = std::numeric_limits<double>::quiet_NaN();  // its session's mean
  std::optional<ImuErrors> predicted;  // a thermal model's set at this session's temperature
  double session_temperature_c = std::numeric_limits<double>::quiet_NaN();  // this session's mean
};

enum class ChangeReferenceKind { None, Previous, Model };

struct ParamVerdict {
  double estimate = 0.0, sigma = 0.0;  // SI
  std::optional<double> previous;      // the reference's value (previous set or model), SI
  std::optional<double> change;        // estimate - previous, SI
  ParamLimit limit;
  // k * sigma, SI, where a guard band (k > 0) widened a change that was compared.
  std::optional<double> guard;
  // Which limit the row fails: the 1-sigma's, the change's (with the guard band).
  bool sigma_failed = false, change_failed = false;
  // The row fails only because of the guard band: it passes at k = 0.
  bool guard_decided = false;
  bool passed = true;
  // "ok", or why it failed in user units: "1-sigma 0.012 > 0.01 deg/h",
  // "change 0.018 + 2 x 1-sigma 0.0035 = 0.025 exceeds 0.02 deg/h (guard
  // band)" where only the guard band fails it. A change limit without a
  // previous value is noted but passes.
  std::string reason;
};

// The stand's calibration certificate on the session's date (judge_certificate).
struct CertificateVerdict {
  bool judged = false;  // a station record was given
  std::string number, due, session_date;
  CertificateState state = CertificateState::Valid;
  bool rejects = false;  // not valid, and the limits reject such sessions
  // "certificate C-1 valid on 2026-12-24 (due 2027-06-30)", "... overdue on
  // ... : flagged, not rejected (reject_overdue_certificate is false)".
  std::string reason;
};

struct AcceptanceResult {
  bool passed = true;
  bool has_previous = false;  // the change limits had a reference (kind != None)
  ChangeReferenceKind change_reference = ChangeReferenceKind::None;
  // Which reference the change limits used, or why none: "the previous
  // accepted set at 21.4 degC (this session 22.0 degC)", "the thermal model
  // at 35.2 degC", "no earlier session within 5 degC: change limit not applied".
  std::string change_reason;
  // Why the sigma cannot be trusted (require_consistency); any entry fails the verdict.
  std::vector<std::string> consistency_problems;
  // The data against the error model (model_check.h); made and failed fails the verdict.
  ModelCheck model_check;
  bool model_check_failed() const { return model_check.made && !model_check.passed; }
  std::array<ParamVerdict, kNumCalibParams> parameters;  // state order
  double guard_band_sigma = 0.0;                         // the limits' k
  CertificateVerdict certificate;                        // judged only with a station record
  int failed_count() const;
  int guard_decided_count() const;
};

// Checks every parameter of `result` (value and 1-sigma; a missing sigma
// fails every sigma limit) against `limits`, and the change against
// `previous` when given.
AcceptanceResult evaluate_acceptance(const AcceptanceLimits& limits, const ParameterSet& result,
                                     const std::optional<ImuErrors>& previous);
AcceptanceResult evaluate_acceptance(const AcceptanceLimits& limits, const ParameterSet& result,
                                     const ChangeReference& reference);

// The verdict on a calibration, the same in the batch, the GUI and device
// sessions: evaluate_acceptance of its estimate and sigma, failed as well when
// its own data contradict its sigma (result.consistency, whose problems the
// verdict then lists) or when the data show an effect its model leaves out
// (result.model_check).
AcceptanceResult judge_calibration(const AcceptanceLimits& limits, const CalibrationResult& result,
                                   const std::optional<ImuErrors>& previous);
// The same with a reference; its session_temperature_c, when NaN, is the
// result's mean temperature.
AcceptanceResult judge_calibration(const AcceptanceLimits& limits, const CalibrationResult& result,
                                   ChangeReference reference);

// The certificate of the session's stand on its date (YYYY-MM-DD) into
// a.certificate; a certificate that is not valid fails a.passed when
// limits.reject_overdue_certificate.
void judge_certificate(AcceptanceResult& a, const AcceptanceLimits& limits, const StationRecord& station,
                       const std::string& session_date);

// A verification's drift against limits.max_drift_m_s: passed, and "ok",
// "no drift limit" or why it failed in nmi/h ("drift 0.31 > 0.2 nmi/h").
struct DriftVerdict {
  bool passed = true;
  std::optional<double> limit_m_s;
  std::string reason;
};
DriftVerdict evaluate_drift(const AcceptanceLimits& limits, double drift_m_s);

// The verdicts as JSON "rinscal-acceptance/1" (docs/formats.md), user units,
// with the noise the sigma rests on (its "noise" member, add_noise_report).
std::string acceptance_to_json(const AcceptanceResult& acceptance, const std::string& limits_name,
                               const NoiseReport& noise);

// What a stored rinscal-acceptance/1 (acceptance_to_json) records besides the
// verdicts, which a reopened session judges again from its estimate.
struct StoredAcceptance {
  std::string limits_name;
  std::optional<ImuErrors> previous;  // the set it was compared with, SI
  // The noise the sigma rested on and the consistency verdict, in documents
  // written since both were recorded.
  struct Noise {
    NoiseReport report;
    Consistency consistency;
  };
  std::optional<Noise> noise;
  // The model check, in documents written since it was made.
  std::optional<ModelCheck> model_check;
  // The certificate verdict, in documents judged with a station record.
  std::optional<CertificateVerdict> certificate;
};
// std::runtime_error for text that is not a JSON object.
StoredAcceptance acceptance_from_json(const std::string& text);

}  // namespace rinscal
