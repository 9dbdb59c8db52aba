#include "rinscal/verification/free_navigation.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/math/units.h"
#include "rinscal/nav/sample_gap.h"

namespace rinscal {
namespace {

std::optional<double> metadata_number(const LogHeader& h, const char* key) {
  for (const auto& [k, v] : h.metadata) {
    if (k != key) continue;
    double x = 0.0;
    const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
    if (r.ec == std::errc() && r.ptr == v.data() + v.size() && std::isfinite(x)) return x;
  }
  return std::nullopt;
}

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  return buf;
}

}  // namespace

std::optional<Mat3> declared_base_attitude(const LogHeader& header) {
  const auto heading = metadata_number(header, "base_heading_deg");
  const auto pitch = metadata_number(header, "base_pitch_deg");
  const auto roll = metadata_number(header, "base_roll_deg");
  if (!heading || !pitch || !roll) return std::nullopt;
  return dcm_n_b_from_hpr(units::deg(*heading), units::deg(*pitch), units::deg(*roll));
}

FreeNavigation::FreeNavigation(const Site& site, double rate_hz, const ImuErrors& compensation,
                               VerificationSettings settings, std::optional<Mat3> C_n_b,
                               std::optional<ParameterCovariance> covariance)
    : site_(site),
      dt_(1.0 / rate_hz),
      compensation_errors_(compensation),
      compensation_(compensation),
      settings_(std::move(settings)),
      C_n_b_(C_n_b),
      dwell_(std::make_unique<SampleStore>()),
      window_(std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(0.1 * rate_hz)))),
      covariance_(covariance),
      C_n_b_reference_(C_n_b) {
  result_.attitude_from_log = C_n_b.has_value();
}

void FreeNavigation::push(const ImuSample& s) {
  if (!result_.error.empty()) return;
  // Free navigation integrates every increment: a lost one is a lost rotation.
  if (samples_ > 0 && is_gap(s.t_s - last_t_s_, dt_)) {
    result_.error = "gap of " + seconds(s.t_s - last_t_s_ - dt_) + " s after t = " + seconds(last_t_s_) +
                    " s: free navigation needs every sample";
    return;
  }
  ++samples_;
  last_t_s_ = s.t_s;
  if (!filter_) {
    dwell_->push(s);
    const std::size_t n = dwell_->size();
    if (n % window_ != 0) return;
    Vec3 sum = Vec3::Zero();
    for (std::size_t k = n - window_; k < n; ++k) sum += (*dwell_)[k].dtheta_rad;
    if (sum.norm() / (static_cast<double>(window_) * dt_) > settings_.static_rate_threshold_rad_s) align();
    return;
  }
  navigate(s);
}

void FreeNavigation::align() {
  const SampleStore& d = *dwell_;
  // The calibration's dwell and coarse alignment (calibrator.h), then the
  // filter on that dwell with zero-velocity and known-position updates: a
  // fine alignment whose covariance is where the prediction starts.
  const std::size_t end = static_dwell_end(d, d.size(), settings_.static_rate_threshold_rad_s);
  if (end < 10 * window_) {
    result_.error = "no initial static dwell to align on (needed: at least 1 s without gimbal motion)";
    return;
  }
  CalibrationSettings noise;
  noise.filter = settings_.filter;
  noise.noise_origin = settings_.noise_origin;
  noise.identify_noise = settings_.identify_noise;
  // The calibration also takes noise the data show to be larger without
  // pinning it down (a conservative sigma). Here the noise also weights the
  // fine alignment: one dwell whose white noise its pulse quantization hides
  // reads several times too noisy and would align worse. So only a usable
  // identification is taken.
  result_.noise = resolve_noise(noise, identify_noise(d, end, settings_.static_rate_threshold_rad_s),
                                UnpinnedNoise::Ignored);
  settings_.filter.gyro_arw_rad_sqrt_s = result_.noise.gyro_arw_rad_sqrt_s;
  settings_.filter.accel_vrw_m_s_sqrt_s = result_.noise.accel_vrw_m_s_sqrt_s;
  const DwellAlignment coarse = align_on_dwell(d, 0, end, dt_, site_, compensation_errors_, settings_.filter);
  filter_.emplace(settings_.filter, site_, coarse.nav, compensation_errors_, coarse.level_sigma_rad,
                  coarse.heading_sigma_rad, TimeDirection::Forward);
  if (covariance_) influence_.emplace(coarse.nav, compensation_errors_.outer_lever_arm);
  for (std::size_t k = 0; k < end; ++k) {
    if (!filter_->process(d[k].dtheta_rad, d[k].dv_m_s, dt_)) {
      result_.error = "fine alignment failed at t = " + seconds(d[k].t_s) + " s: " + filter_->error();
      return;
    }
    track(d[k], true);
  }
  filter_->end_horizontal_measurements();
  result_.alignment_s = static_cast<double>(end) * dt_;
  const StateMatrix& P = filter_->covariance();
  result_.alignment_level_sigma_rad =
      std::sqrt(0.5 * (P(idx::ATT, idx::ATT) + P(idx::ATT + 1, idx::ATT + 1)));
  result_.alignment_heading_sigma_rad = std::sqrt(P(idx::ATT + 2, idx::ATT + 2));
  nav_start_s_ = d[end - 1].t_s;
  next_point_s_ = nav_start_s_;
  add_point(d[end - 1]);
  for (std::size_t k = end; k < d.size(); ++k)
    if (!navigate(d[k])) return;
  dwell_.reset();
}

bool FreeNavigation::navigate(const ImuSample& s) {
  if (!filter_->process(s.dtheta_rad, s.dv_m_s, dt_)) {
    result_.error = "navigation failed at t = " + seconds(s.t_s) + " s: " + filter_->error();
    return false;
  }
  track(s, false);
  if (s.t_s >= next_point_s_ - 0.5 * dt_) add_point(s);
  return true;
}

void FreeNavigation::track(const ImuSample& s, bool horizontal) {
  if (!influence_) return;
  // A measurement update shows in the filter's innovation statistics.
  const bool updated = filter_->take_nis().count > 0;
  Vec3 dtheta, dv;
  compensation_.apply(s.dtheta_rad, s.dv_m_s, dt_, dtheta, dv);
  influence_->add(dtheta, dv, dt_);
  if (updated) influence_->update(*filter_, settings_.filter, horizontal);
}

void FreeNavigation::add_point(const ImuSample& s) {
  next_point_s_ += settings_.series_interval_s;
  const NavState& nav = filter_->nav();
  const Mat3 C_n_I = nav.C_n_I();
  Vec3 dtheta, dv;
  compensation_.apply(s.dtheta_rad, s.dv_m_s, dt_, dtheta, dv);
  // Where the IMU solution puts the rotation centre (the calibration's measurement, calibration_filter.h).
  const LinearisationPoint lp{C_n_I,        nav.v_n,      nav.position,          dtheta / dt_,
                              Vec3::Zero(), Vec3::Zero(), TimeDirection::Forward};
  const CentreMeasurement m = centre_measurement(lp, compensation_errors_.outer_lever_arm);
  const double L = site_.latitude_rad, h = site_.height_m;
  const double rm = meridian_radius(L) + h, rn = prime_vertical_radius(L) + h;
  VerificationPoint p;
  p.t_s = s.t_s;
  p.position_error_m = Vec3((m.p_centre.y() - site_.longitude_rad) * rn * std::cos(L),
                            (m.p_centre.x() - site_.latitude_rad) * rm, m.p_centre.z() - site_.height_m);
  p.velocity_error_m_s = m.v_centre_n;
  const Mat3 C_n_b = s.has_gimbal() ? Mat3(C_n_I * dcm_b_I(s.outer_rad, s.inner_rad).transpose()) : C_n_I;
  if (!C_n_b_reference_) C_n_b_reference_ = C_n_b;
  p.attitude_error_rad = rotvec_from_dcm(*C_n_b_reference_ * C_n_b.transpose());
  p.radial_error_m = p.position_error_m.head<2>().norm();
  const StateMatrix& P = filter_->covariance();
  p.predicted_radial_rms_m = std::sqrt(P(idx::POS, idx::POS) * rm * rm +
                                       P(idx::POS + 1, idx::POS + 1) * std::pow(rn * std::cos(L), 2));
  p.predicted_heading_sigma_rad = std::sqrt(P(idx::ATT + 2, idx::ATT + 2));
  if (influence_) {
    const HorizontalSensitivity g = influence_->horizontal_centre(m, nav.position);
    p.predicted_radial_rms_with_calibration_m = std::sqrt(
        p.predicted_radial_rms_m * p.predicted_radial_rms_m + (g * *covariance_ * g.transpose()).trace());
  }

  const double tau = s.t_s - nav_start_s_;
  sum_rt_ += p.radial_error_m * tau;
  sum_pt_ += p.predicted_radial_rms_m * tau;
  sum_ct_ += p.predicted_radial_rms_with_calibration_m * tau;
  sum_tt_ += tau * tau;
  VerificationSummary& sum = result_.summary;
  sum.max_position_error_m = std::max(sum.max_position_error_m, p.radial_error_m);
  sum.max_velocity_error_m_s = std::max(sum.max_velocity_error_m_s, p.velocity_error_m_s.head<2>().norm());
  sum.max_heading_error_rad = std::max(sum.max_heading_error_rad, std::abs(p.attitude_error_rad.z()));
  result_.series.push_back(p);
}

VerificationResult FreeNavigation::finish() {
  if (result_.error.empty() && !filter_) {
    if (samples_ == 0)
      result_.error = "no samples";
    else
      result_.error =
          "the log never leaves its initial static dwell: nothing to navigate after the alignment";
  }
  if (result_.error.empty() && result_.series.size() < 2)
    result_.error =
        "less than " + seconds(settings_.series_interval_s) + " s of navigation after the alignment";
  if (!result_.error.empty()) return result_;
  VerificationSummary& sum = result_.summary;
  const VerificationPoint& last = result_.series.back();
  sum.navigation_s = last.t_s - nav_start_s_;
  sum.final_position_error_m = last.radial_error_m;
  sum.final_heading_error_rad = last.attitude_error_rad.z();
  sum.drift_m_s = sum_rt_ / sum_tt_;
  sum.predicted_drift_m_s = sum_pt_ / sum_tt_;
  sum.predicted_final_radial_rms_m = last.predicted_radial_rms_m;
  if (influence_) {
    RadialPrediction c;
    c.final_radial_rms_m = last.predicted_radial_rms_with_calibration_m;
    for (const VerificationPoint& p : result_.series)
      c.max_radial_rms_m = std::max(c.max_radial_rms_m, p.predicted_radial_rms_with_calibration_m);
    c.drift_m_s = sum_ct_ / sum_tt_;
    sum.with_calibration = c;
  }
  result_.ok = true;
  return result_;
}

}  // namespace rinscal
