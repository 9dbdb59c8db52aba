#include "rinscal/calibration/calibrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <utility>

#include "rinscal/calibration/noise_identification.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/math/units.h"
#include "rinscal/nav/alignment.h"

namespace rinscal {
namespace {

// The sample interval: the median of the first intervals (gaps are rare).
double nominal_interval_s(const SampleStore& s) {
  std::vector<double> d;
  for (std::size_t k = 1; k < s.size() && k <= 1001; ++k) d.push_back(s[k].t_s - s[k - 1].t_s);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

std::size_t window_length(const SampleStore& s) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(0.1 / nominal_interval_s(s))));
}

bool window_moving(const SampleStore& s, std::size_t a, std::size_t b, double threshold) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = a; k < b; ++k) sum += s[k].dtheta_rad;
  const double T = s[b - 1].t_s - (a == 0 ? 2 * s[0].t_s - s[1].t_s : s[a - 1].t_s);
  return sum.norm() / T > threshold;
}

// Gaps up to this long are filled by interpolation (dropped samples).
constexpr double kInterpolatedGapS = 0.05;

// Missing time before sample k beyond its own interval dt (0 without a gap);
// a step over 1.5 intervals is a gap (as find_gaps in imu_log.h).
double gap_before_s(const SampleStore& s, std::size_t k, double dt) {
  if (k == 0) return 0.0;
  const double step = s[k].t_s - s[k - 1].t_s;
  return step > 1.5 * dt ? step - dt : 0.0;
}

StateVector sigma_of(const StateMatrix& P) { return P.diagonal().cwiseMax(0.0).cwiseSqrt(); }

// Start of the static dwell that ends at sample n ([begin, n)), from the
// data itself, with one window of margin.
std::size_t static_dwell_begin(const SampleStore& s, std::size_t n, double threshold) {
  const std::size_t w = window_length(s);
  for (std::size_t b = n; b >= w; b -= w)
    if (window_moving(s, b - w, b, threshold)) return std::min(n, b + w);
  return 0;
}

}  // namespace

std::size_t static_dwell_end(const SampleStore& s, std::size_t n, double threshold) {
  const std::size_t w = window_length(s);
  for (std::size_t a = 0; a + w <= n; a += w)
    if (window_moving(s, a, a + w, threshold)) return a >= w ? a - w : 0;
  return n;
}

void alignment_sigmas(const FilterSettings& fs, const Site& site, double dwell_s, double& level_sigma,
                      double& heading_sigma) {
  const double L = site.latitude_rad;
  level_sigma = std::hypot(fs.prior_sigma.accel_bias.head<2>().norm() / std::sqrt(2.0),
                           fs.accel_vrw_m_s_sqrt_s / std::sqrt(dwell_s)) /
                normal_gravity(L, site.height_m);
  heading_sigma = std::hypot(fs.prior_sigma.gyro_bias.head<2>().norm() / std::sqrt(2.0),
                             fs.gyro_arw_rad_sqrt_s / std::sqrt(dwell_s)) /
                  (wgs84::kOmegaIe * std::cos(L));
}

DwellAlignment align_on_dwell(const SampleStore& s, std::size_t a, std::size_t b, double dt, const Site& site,
                              const ImuErrors& estimate, const FilterSettings& fs) {
  const Compensation comp0(estimate);
  Vec3 sum_w = Vec3::Zero(), sum_f = Vec3::Zero();
  for (std::size_t k = a; k < b; ++k) {
    Vec3 dth, dv;
    comp0.apply(s[k].dtheta_rad, s[k].dv_m_s, dt, dth, dv);
    sum_w += dth;
    sum_f += dv;
  }
  const double T_align = static_cast<double>(b - a) * dt;
  const double L = site.latitude_rad;
  DwellAlignment out;
  alignment_sigmas(fs, site, T_align, out.level_sigma_rad, out.heading_sigma_rad);
  NavState& nav = out.nav;
  nav.q_n_I = Quat(align_from_means(sum_f / T_align, sum_w / T_align, L));
  nav.position = site;
  // The IMU centre sits on the outer lever arm from the rotation centre.
  const double rm = meridian_radius(L) + site.height_m, rn = prime_vertical_radius(L) + site.height_m;
  const Vec3 Cl = nav.C_n_I() * estimate.outer_lever_arm;
  nav.position.latitude_rad += Cl.y() / rm;
  nav.position.longitude_rad += Cl.x() / (rn * std::cos(L));
  nav.position.height_m += Cl.z();
  return out;
}

void Calibrator::push(const ImuSample& s) {
  constexpr double kMaxRate = 1000.0 * units::kDeg;  // rad/s
  constexpr double kMaxForce = 50.0 * units::kG0;    // m/s^2
  std::string why;
  const std::size_t n = samples_.size();
  const double dt = n > 0 ? s.t_s - samples_.back().t_s : 0.0;
  if (!std::isfinite(s.t_s) || !s.dtheta_rad.allFinite() || !s.dv_m_s.allFinite())
    why = "non-finite value";
  else if (n > 0 && !(dt > 0.0))
    why = "time not increasing";
  else if (n > 0 && s.dtheta_rad.norm() > kMaxRate * dt)
    why = "angular rate " + std::to_string(s.dtheta_rad.norm() / dt) + " rad/s beyond 1000 deg/s";
  else if (n > 0 && s.dv_m_s.norm() > kMaxForce * dt)
    why = "specific force " + std::to_string(s.dv_m_s.norm() / dt) + " m/s^2 beyond 50 g";
  if (why.empty()) {
    samples_.push(s);
    return;
  }
  const std::lock_guard<std::mutex> lock(rejected_mutex_);
  ++rejected_count_;
  // The first 20 are named; the rest are counted.
  if (rejected_.size() < 20) rejected_.push_back("t = " + std::to_string(s.t_s) + " s: " + why);
}

Calibrator::Calibrator(const Site& site, CalibrationSettings settings)
    : site_(site), settings_(std::move(settings)) {}

NoiseReport resolve_noise(const CalibrationSettings& settings, NoiseIdentification identified,
                          UnpinnedNoise unpinned) {
  NoiseReport noise;
  noise.gyro_origin = noise.accel_origin = settings.noise_origin;
  noise.gyro_arw_rad_sqrt_s = settings.filter.gyro_arw_rad_sqrt_s;
  noise.accel_vrw_m_s_sqrt_s = settings.filter.accel_vrw_m_s_sqrt_s;
  noise.identified = std::move(identified);
  if (settings.noise_origin != NoiseOrigin::Defaults || !settings.identify_noise) return noise;
  // Each triad on its own: a gyro triad hidden under its pulse quantization
  // keeps the configured noise while the accelerometers' is identified;
  // but where the data show beyond doubt more noise than configured
  // (shows_more_noise, the test of check_consistency), the filter takes
  // what they show.
  const NoiseIdentification& id = noise.identified;
  const auto more = [&id, unpinned](int triad, double configured) {
    if (unpinned == UnpinnedNoise::Ignored) return false;
    for (int axis = 3 * triad; axis < 3 * triad + 3; ++axis)
      if (shows_more_noise(id, axis, configured)) return true;
    return false;
  };
  if (id.gyro_usable || more(0, noise.gyro_arw_rad_sqrt_s)) {
    noise.gyro_arw_rad_sqrt_s = id.gyro_arw_rad_sqrt_s;
    noise.gyro_origin = NoiseOrigin::Identified;
  }
  if (id.accel_usable || more(1, noise.accel_vrw_m_s_sqrt_s)) {
    noise.accel_vrw_m_s_sqrt_s = id.accel_vrw_m_s_sqrt_s;
    noise.accel_origin = NoiseOrigin::Identified;
  }
  return noise;
}

CalibrationResult Calibrator::run(CalibrationObserver* observer, const std::atomic<bool>* stop) const {
  CalibrationResult result;
  const SampleStore& s = samples_;
  const bool online = settings_.online;
  auto stopped = [&] { return stop && stop->load(std::memory_order_relaxed); };
  auto finished = [&] { return !online || finished_.load(std::memory_order_acquire); };
  // Online the data arrive at the live rate: a short sleep while waiting.
  auto wait = [] { std::this_thread::sleep_for(std::chrono::milliseconds(2)); };
  if (online) {
    while (!finished() && !(settings_.t_c_s > 0.0 && s.size() > 0 && s.back().t_s >= settings_.t_c_s)) {
      if (stopped()) {
        result.cancelled = true;
        return result;
      }
      wait();
    }
  }
  // The first pass covers the data up to t_c (online, when set), else all.
  if (finished()) {
    const std::lock_guard<std::mutex> lock(rejected_mutex_);
    if (rejected_count_ * 100 > s.size() + rejected_count_) {
      result.error = "the data are not usable: " + std::to_string(rejected_count_) + " of " +
                     std::to_string(s.size() + rejected_count_) + " samples are invalid, the first at " +
                     rejected_.front();
      return result;
    }
  }
  std::size_t N = s.size();
  if (online && settings_.t_c_s > 0.0)
    while (N > 0 && s[N - 1].t_s > settings_.t_c_s) --N;
  if (N < kMinSamples) {
    result.error = "too few samples to calibrate (" + std::to_string(N) + ")";
    return result;
  }
  const bool backtracking = settings_.scheme == Scheme::Backtracking;
  const int rounds = backtracking ? std::max(1, settings_.rounds) : 1;
  const int passes = backtracking ? 2 * rounds : 1;
  const std::size_t progress_every = std::max<std::size_t>(1, N / 500);
  const double dt = nominal_interval_s(s);
  // The white noise: identified from the data unless settings or the unit set it (noise_identification.h).
  result.noise = resolve_noise(settings_, identify_noise(s, N, settings_.static_rate_threshold_rad_s));
  const NoiseReport& noise = result.noise;
  // A triad the dwells do not resolve is said in the noise report; no dwell at all is a warning.
  if (settings_.noise_origin == NoiseOrigin::Defaults && settings_.identify_noise &&
      noise.identified.dwells.empty())
    result.warnings.push_back(noise.identified.reason + "; the filter uses the default noise");
  FilterSettings fs = settings_.filter;
  fs.gyro_arw_rad_sqrt_s = noise.gyro_arw_rad_sqrt_s;
  fs.accel_vrw_m_s_sqrt_s = noise.accel_vrw_m_s_sqrt_s;

  CalibrationProgress progress;
  progress.rounds = rounds;
  progress.phase = Phase::Alignment;
  if (observer) observer->on_progress(progress);

  // Coarse alignment on the dwell that starts the first pass: at t_c (the
  // end) for backtracking, at the start for the traditional scheme.
  std::size_t a = 0, b = 0;
  if (backtracking) {
    a = static_dwell_begin(s, N, settings_.static_rate_threshold_rad_s);
    b = N;
  } else {
    b = static_dwell_end(s, N, settings_.static_rate_threshold_rad_s);
  }
  if (b < a + 10) {
    result.error = std::string("no static dwell at the ") + (backtracking ? "end" : "start") +
                   " of the data to align on (needed: at least 10 samples without gimbal motion)";
    return result;
  }
  const DwellAlignment alignment = align_on_dwell(s, a, b, dt, site_, settings_.initial_estimate, fs);
  result.alignment_heading_sigma_rad = alignment.heading_sigma_rad;
  CalibrationFilter filter(fs, site_, alignment.nav, settings_.initial_estimate, alignment.level_sigma_rad,
                           alignment.heading_sigma_rad,
                           backtracking ? TimeDirection::Reverse : TimeDirection::Forward);

  double done = 0.0;
  auto history_point = [&](double t, int pass) {
    HistoryPoint h;
    h.t_s = t;
    h.pass = pass;
    h.direction = filter.direction();
    h.estimate.head<idx::CALIB>() = filter.last_correction().head<idx::CALIB>();
    h.estimate.tail<kNumCalibParams>() = filter.estimate().to_vector();
    h.sigma = sigma_of(filter.covariance());
    result.history.push_back(h);
    if (observer) observer->on_history(h);
  };

  // A short gap (dropped samples) is filled with raw increments interpolated
  // between its neighbours, which then go through the compensation and the
  // filter like any sample. A longer one is crossed with what the gimbal
  // encoders say happened in it (DESIGN: never integrate across a gap): their
  // 20 arcsec, and the lever-arm motion (10 cm/s, 10 cm) of a turning gimbal,
  // go into the covariance. Without encoders the gimbal is taken to have
  // stood still, which holds in a dwell; the result says so.
  auto cross_gap = [&](std::size_t before, std::size_t after, int pass) -> bool {
    const double gap = gap_before_s(s, after, dt);
    if (gap <= kInterpolatedGapS) {
      const auto missing = static_cast<int>(std::lround(gap / dt));
      for (int m = 1; m <= missing; ++m) {
        const int j = filter.direction() == TimeDirection::Forward ? m : missing + 1 - m;
        const double w = static_cast<double>(j) / (missing + 1);
        if (!filter.process_interpolated((1 - w) * s[before].dtheta_rad + w * s[after].dtheta_rad,
                                         (1 - w) * s[before].dv_m_s + w * s[after].dv_m_s, dt))
          return false;
      }
      return true;
    }
    const bool encoders = s[before].has_gimbal() && s[after].has_gimbal();
    const Vec3 dtheta = encoders
                            ? rotvec_from_dcm(dcm_b_I(s[before].outer_rad, s[before].inner_rad).transpose() *
                                              dcm_b_I(s[after].outer_rad, s[after].inner_rad))
                            : Vec3::Zero();
    const bool turned = dtheta.norm() > 0.0;
    filter.bridge_gap(dtheta, gap, turned ? units::arcsec(20.0) : 0.0, turned ? 0.1 : 0.0,
                      turned ? 0.1 : 0.0);
    if (pass == 0 && !encoders)
      result.warnings.push_back("gap of " + std::to_string(gap) +
                                " s after t = " + std::to_string(s[before].t_s) +
                                " s crossed without encoder angles, assuming the gimbal stood still");
    return true;
  };
  auto diverged = [&](double t) {
    result.error = "filter diverged at t = " + std::to_string(t) + " s: " + filter.error();
    return result;
  };

  auto cancel = [&] {
    result.cancelled = true;
    result.estimate = filter.estimate();
    result.filter_sigma = ImuErrors::from_vector(sigma_of(filter.covariance()).tail<kNumCalibParams>());
    result.sigma = result.filter_sigma;
    result.final_nav = filter.nav();
    return result;
  };
  for (int pass = 0; pass < passes; ++pass) {
    const bool reverse = backtracking && pass % 2 == 0;
    filter.set_direction(reverse ? TimeDirection::Reverse : TimeDirection::Forward);
    progress.phase = reverse ? Phase::Reverse : Phase::Forward;
    progress.round = pass / 2 + 1;
    // A later reverse pass covers the data there are when it starts; a
    // forward pass runs on as long as data arrive (online).
    if (reverse && pass > 0) N = s.size();
    double next_history = reverse ? s[N - 1].t_s : s[0].t_s;
    for (std::size_t i = 0;; ++i) {
      if (reverse ? i == N : i >= N) {
        if (reverse) break;
        while ((N = s.size()) <= i && !finished()) {
          if (stopped()) return cancel();
          wait();
        }
        if (i >= N) break;
      }
      const std::size_t k = reverse ? N - 1 - i : i;
      if (!reverse && gap_before_s(s, k, dt) > 0.0 && !cross_gap(k - 1, k, pass)) return diverged(s[k].t_s);
      if (!filter.process(s[k].dtheta_rad, s[k].dv_m_s, dt)) return diverged(s[k].t_s);
      if (reverse && gap_before_s(s, k, dt) > 0.0 && !cross_gap(k - 1, k, pass)) return diverged(s[k].t_s);
      const double t = reverse ? s[k].t_s - dt : s[k].t_s;
      if (reverse ? t <= next_history : t >= next_history) {
        history_point(t, pass);
        next_history += reverse ? -settings_.history_interval_s : settings_.history_interval_s;
      }
      if (i % progress_every == 0) {
        if (stopped()) return cancel();
        if (observer) {
          const double total = static_cast<double>(passes) * static_cast<double>(s.size());
          progress.fraction = std::min(1.0, (done + static_cast<double>(i)) / total);
          progress.data_time_s = t;
          progress.behind_s = s.back().t_s - t;
          observer->on_progress(progress);
        }
      }
    }
    done += static_cast<double>(N);
    const auto nis = filter.take_nis();
    PassSummary summary;
    summary.round = pass / 2 + 1;
    summary.direction = filter.direction();
    summary.measurements = nis.count;
    summary.mean_nis = nis.count ? nis.sum / nis.count : 0.0;
    for (int row = 0; row < kMeasurementRows; ++row)
      summary.row_nis[row] = nis.count ? nis.row_sum[row] / nis.count : 0.0;
    summary.estimate = filter.estimate();
    result.passes.push_back(summary);
    if (pass == 0)
      result.sigma = ImuErrors::from_vector(sigma_of(filter.covariance()).tail<kNumCalibParams>());
  }
  {
    const std::lock_guard<std::mutex> lock(rejected_mutex_);
    for (const std::string& r : rejected_) result.warnings.push_back("sample rejected at " + r);
    if (rejected_count_ > rejected_.size())
      result.warnings.push_back("and " + std::to_string(rejected_count_ - rejected_.size()) +
                                " more samples rejected");
  }
  result.ok = true;
  result.estimate = filter.estimate();
  result.filter_sigma = ImuErrors::from_vector(sigma_of(filter.covariance()).tail<kNumCalibParams>());
  result.final_nav = filter.nav();
  std::vector<double> mean_nis;
  for (const PassSummary& p : result.passes) mean_nis.push_back(p.mean_nis);
  result.consistency = check_consistency(noise.identified, noise.gyro_arw_rad_sqrt_s,
                                         noise.accel_vrw_m_s_sqrt_s, mean_nis, kMeasurementRows);
  progress.fraction = 1.0;
  if (observer) observer->on_progress(progress);
  return result;
}

}  // namespace rinscal
