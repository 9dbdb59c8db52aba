#include "rinscal/calibration/noise_identification.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rinscal/math/units.h"
#include "rinscal/nav/sample_gap.h"

namespace rinscal {

const char* noise_origin_name(NoiseOrigin origin) {
  switch (origin) {
    case NoiseOrigin::Defaults:
      return "defaults";
    case NoiseOrigin::Identified:
      return "identified";
    case NoiseOrigin::Unit:
      return "unit";
    case NoiseOrigin::Settings:
      return "settings";
  }
  return "";
}

std::vector<StaticInterval> static_dwells(const SampleStore& s, std::size_t n,
                                          double static_rate_threshold_rad_s, double settle_s) {
  std::vector<StaticInterval> dwells;
  if (n < 2) return dwells;
  const double dt = (s[n - 1].t_s - s[0].t_s) / static_cast<double>(n - 1);
  const std::size_t w = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(0.1 / dt)));
  // [start of the run, end of the last still window] in time.
  double run_t0 = 0.0, run_t1 = 0.0;
  bool in_run = false;
  const auto close_run = [&] {
    const StaticInterval d{run_t0 + settle_s, run_t1 - settle_s};
    if (in_run && d.t1_s - d.t0_s >= kMinDwellS) dwells.push_back(d);
    in_run = false;
  };
  for (std::size_t a = 0; a + w <= n; a += w) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t k = a; k < a + w; ++k) sum += s[k].dtheta_rad;
    const double t0 = a == 0 ? s[0].t_s - dt : s[a - 1].t_s, t1 = s[a + w - 1].t_s;
    // A gap in the data ends a dwell: the Allan sums assume uniform samples.
    const bool gap = is_gap(t1 - t0, dt * static_cast<double>(w));
    const bool still = !gap && sum.norm() / (t1 - t0) <= static_rate_threshold_rad_s;
    if (still && !in_run) {
      run_t0 = t0;
      in_run = true;
    }
    if (!still) close_run();
    if (still) run_t1 = t1;
  }
  close_run();
  return dwells;
}

NoiseIdentification identify_noise(const SampleStore& s, std::size_t n, double static_rate_threshold_rad_s) {
  NoiseIdentification id;
  id.dwells = static_dwells(s, n, static_rate_threshold_rad_s);
  for (const StaticInterval& d : id.dwells) id.static_s += d.t1_s - d.t0_s;
  if (id.dwells.empty()) {
    id.reason = "no static dwell of at least " + std::to_string(static_cast<int>(kMinDwellS)) +
                " s in the data to identify the noise from";
    return id;
  }
  // The first n samples as the Allan code reads them (size() and operator[]).
  struct Prefix {
    const SampleStore& s;
    std::size_t n;
    std::size_t size() const { return n; }
    ImuSample operator[](std::size_t k) const { return s[k]; }
  };
  AllanOptions options;
  options.points_per_octave = 2;
  id.curve = allan_deviation(Prefix{s, n}, id.dwells, options);
  id.terms = fit_noise_terms(id.curve);
  for (int triad = 0; triad < 2; ++triad) {
    double worst = 0.0, misfit = 0.0;
    for (int axis = 3 * triad; axis < 3 * triad + 3; ++axis) {
      const NoiseTerms& t = id.terms[axis];
      worst = std::max(worst, t.white.value > 0.0 ? t.white.sigma / t.white.value : 1e9);
      misfit = std::max(misfit, t.chi2_per_dof);
      double& noise = triad == 0 ? id.gyro_arw_rad_sqrt_s : id.accel_vrw_m_s_sqrt_s;
      noise = std::max(noise, t.white.value);
    }
    const bool usable = worst <= kMaxWhiteRelativeSigma && misfit <= kMaxFitChi2;
    (triad == 0 ? id.gyro_usable : id.accel_usable) = usable;
    if (usable) continue;
    char text[200];
    std::snprintf(text, sizeof text,
                  "%s%s: the %.0f s of static dwells give the white noise to %.0f %% (1-sigma; %.0f %% "
                  "needed), fit misfit %.1f (at most %.0f)",
                  id.reason.empty() ? "" : "; ", triad == 0 ? "gyros" : "accelerometers", id.static_s,
                  100.0 * std::min(worst, 9.99), 100.0 * kMaxWhiteRelativeSigma, misfit, kMaxFitChi2);
    id.reason += text;
  }
  return id;
}

double white_noise_sigma(const NoiseTerms& terms) {
  return terms.white.sigma * std::sqrt(std::max(1.0, terms.chi2_per_dof));
}

bool shows_more_noise(const NoiseIdentification& id, int axis, double filter_noise) {
  if (id.dwells.empty()) return false;
  const NoiseTerms& t = id.terms[axis];
  const double excess = t.chi2_per_dof <= kMaxFitChi2 ? kMaxNoiseExcess : kMaxNoiseExcessPoorFit;
  return t.white.value - 2.0 * white_noise_sigma(t) > excess * filter_noise;
}

Consistency check_consistency(const NoiseIdentification& id, double gyro_arw_rad_sqrt_s,
                              double accel_vrw_m_s_sqrt_s, const std::vector<PassNis>& passes,
                              double meas_velocity_sigma_m_s, double meas_position_sigma_m) {
  Consistency c;
  char text[400];
  for (int axis = 0; axis < kNumNoiseAxes; ++axis) {
    const double white = id.terms[axis].white.value, sigma = white_noise_sigma(id.terms[axis]);
    const bool gyro = axis < 3;
    const double filter = gyro ? gyro_arw_rad_sqrt_s : accel_vrw_m_s_sqrt_s;
    if (!shows_more_noise(id, axis, filter)) continue;
    const double k = gyro ? units::to_deg_per_sqrt_h(1.0) : units::to_ug_per_sqrt_hz(1.0);
    std::snprintf(
        text, sizeof text,
        "%s %c: the data show white noise %.3g +- %.2g %s, above the filter's %.3g: the sigma is optimistic",
        gyro ? "gyro" : "accelerometer", "xyz"[axis % 3], white * k, sigma * k,
        gyro ? "deg/sqrt(h)" : "ug/sqrt(Hz)", filter * k);
    c.problems.push_back(text);
  }
  struct Rows {
    const char* name;
    double nis, sigma;
    const char *unit, *field;
  };
  for (std::size_t p = 0; p < passes.size(); ++p) {
    for (const Rows& r :
         {Rows{"velocity", passes[p].velocity, meas_velocity_sigma_m_s, "m/s", "velocity_sigma_m_s"},
          Rows{"position", passes[p].position, meas_position_sigma_m, "m", "position_sigma_m"}}) {
      if (r.nis <= kMaxNisPerRow) continue;
      // The measurement noise dominates a row's predicted innovation when
      // the base moves: its sigma times the ratio is about what the rows hold.
      std::snprintf(
          text, sizeof text,
          "pass %zu: the %s innovations are %.1f times larger than the filter predicts (NIS %.2f per "
          "row, at most %.1f): the base moves more than measurement.%s (%.2g %s) allows; it needs at "
          "least %.2g %s",
          p + 1, r.name, std::sqrt(r.nis), r.nis, kMaxNisPerRow, r.field, r.sigma, r.unit,
          r.sigma * std::sqrt(r.nis), r.unit);
      c.problems.push_back(text);
    }
  }
  c.ok = c.problems.empty();
  return c;
}

}  // namespace rinscal
