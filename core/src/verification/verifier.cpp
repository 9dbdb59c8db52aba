#include "rinscal/verification/verifier.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "rinscal/io/document/noise_file.h"
#include "rinscal/math/units.h"

namespace rinscal {

Verifier::Verifier(const LogHeader& header, const ImuErrors& parameters, const VerificationSettings& settings,
                   std::optional<ParameterCovariance> covariance)
    : header_(header),
      with_(header.site, header.rate_hz, parameters, settings, declared_base_attitude(header), covariance),
      without_(header.site, header.rate_hz, ImuErrors{}, settings, declared_base_attitude(header)) {}

Verifier::Verifier(const LogHeader& header, const ThermalModel& thermal, const VerificationSettings& settings)
    : Verifier(header, thermal.at_reference, settings) {
  thermal_ = thermal;
}

void Verifier::push(const ImuSample& raw) {
  if (samples_++ == 0) first_t_s_ = raw.t_s;
  last_t_s_ = raw.t_s;
  const double t_c = raw.temperature_c;
  if (raw.has_temperature() && t_c >= kMinTemperatureC && t_c <= kMaxTemperatureC) {
    temperature_.add(raw.t_s, t_c);
    if (thermal_ && t_c != thermal_at_c_) {
      thermal_compensation_ = Compensation(thermal_->at(t_c));
      thermal_at_c_ = t_c;
    }
  }
  const ImuSample s = to_increments(header_, raw);
  without_.push(s);
  if (!thermal_ || std::isnan(thermal_at_c_)) {
    with_.push(s);
    return;
  }
  const double dt = 1.0 / header_.rate_hz;
  Vec3 dtheta, dv;
  thermal_compensation_.apply(s.dtheta_rad, s.dv_m_s, dt, dtheta, dv);
  const ImuErrors& reference = thermal_->at_reference;
  const Vec3 w = dtheta / dt, f = dv / dt;
  ImuSample at_reference = s;
  at_reference.dtheta_rad = measured_rate(reference, w) * dt;
  // The delay, which measured_force leaves out, to the first order Compensation undoes it to.
  at_reference.dv_m_s = measured_force(reference, f - reference.accel_delay_s * f.cross(w), w) * dt;
  with_.push(at_reference);
}

Verification Verifier::finish() {
  Verification v;
  v.compensated = with_.finish();
  v.uncompensated = without_.finish();
  v.samples = samples_;
  v.rate_hz = header_.rate_hz;
  v.duration_s = samples_ ? span_s() + 1.0 / header_.rate_hz : 0.0;
  v.temperature = temperature_.result();
  v.thermal = thermal_.has_value();
  if (v.compensated.ok) v.consistency = evaluate_consistency(v.compensated);
  return v;
}

namespace {

using json = nlohmann::ordered_json;

json figures_json(const VerificationResult& r) {
  const VerificationSummary& s = r.summary;
  return {{"max_position_error_m", s.max_position_error_m},
          {"final_position_error_m", s.final_position_error_m},
          {"drift_nmi_per_h", units::to_nmi_per_h(s.drift_m_s)},
          {"final_heading_error_arcsec", units::to_arcsec(s.final_heading_error_rad)},
          {"max_position_error_nmi", units::to_nmi(s.max_position_error_m)},
          {"max_heading_error_arcsec", units::to_arcsec(s.max_heading_error_rad)},
          {"max_velocity_error_m_s", s.max_velocity_error_m_s},
          {"alignment_heading_sigma_arcsec", units::to_arcsec(r.alignment_heading_sigma_rad)},
          {"predicted_drift_nmi_per_h", units::to_nmi_per_h(s.predicted_drift_m_s)},
          {"predicted_final_radial_rms_m", s.predicted_final_radial_rms_m}};
}

json with_calibration_json(const VerificationSummary& s) {
  if (!s.with_calibration) return nullptr;
  const RadialPrediction& c = *s.with_calibration;
  return {{"final_radial_rms_m", c.final_radial_rms_m},
          {"max_radial_rms_m", c.max_radial_rms_m},
          {"drift_nmi_per_h", units::to_nmi_per_h(c.drift_m_s)}};
}

}  // namespace

std::string verification_to_json(const Verification& v, const std::string& params_name,
                                 const DriftVerdict& verdict) {
  json j = {{"format", "rinscal-verify/1"},
            {"duration_s", v.duration_s},
            {"rate_hz", v.rate_hz},
            {"parameters", params_name},
            {"alignment_s", v.compensated.alignment_s},
            {"navigation_s", v.compensated.summary.navigation_s},
            {"attitude_reference", v.compensated.attitude_from_log ? "log" : "alignment"},
            {"compensated", figures_json(v.compensated)},
            {"uncompensated", figures_json(v.uncompensated)},
            {"max_drift_nmi_per_h",
             verdict.limit_m_s ? json(units::to_nmi_per_h(*verdict.limit_m_s)) : json(nullptr)},
            {"verdict", verdict.passed ? "pass" : "fail"},
            {"reason", verdict.reason},
            {"consistency",
             {{"verdict", consistency_name(v.consistency.state)},
              {"confidence_sigma", v.consistency.sigma},
              {"largest_ratio", v.consistency.state == VerificationConsistency::CannotJudge
                                    ? json(nullptr)
                                    : json(v.consistency.largest_ratio)},
              {"reason", v.consistency.reason}}},
            {"thermal", v.thermal}};
  j["compensated"]["predicted_with_calibration"] = with_calibration_json(v.compensated.summary);
  if (v.temperature.known())
    j["temperature"] = {{"samples", v.temperature.samples},
                        {"mean_c", v.temperature.mean_c},
                        {"min_c", v.temperature.min_c},
                        {"max_c", v.temperature.max_c},
                        {"rate_c_per_h", v.temperature.rate_c_per_h}};
  // The noise the expectation rests on, as the calibration's result has it.
  return add_noise_report(j.dump(), v.compensated.noise);
}

}  // namespace rinscal
