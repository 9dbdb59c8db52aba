#include "rinscal/calibration/calibrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <optional>
#include <thread>
#include <utility>

#include "rinscal/calibration/gap_crossing.h"
#include "rinscal/calibration/noise_identification.h"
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

StateVector sigma_of(const StateMatrix& P) { return P.diagonal().cwiseMax(0.0).cwiseSqrt(); }
ImuErrors calibration_sigma_of(const StateMatrix& P) {
  const StateVector s = sigma_of(P);
  ImuErrors e = ImuErrors::from_vector(s.segment<kNumCalibParams>(idx::CALIB));
  e.accel_delay_s = s[idx::ACCEL_DELAY];
  return e;
}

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
    if (s.has_temperature()) {
      const std::lock_guard<std::mutex> lock(arrival_mutex_);
      temperature_.add(s.t_s, s.temperature_c);
    }
    return;
  }
  const std::lock_guard<std::mutex> lock(arrival_mutex_);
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

// One run() in its phases: prepare (the data, the noise, the alignment), the
// passes of the scheme, finish. The members are what one phase hands on to
// the next.
class Calibrator::Run {
 public:
  // noise: the data's noise identified beforehand (offline, shared with the
  // model check's run), or null to identify it here.
  Run(const Calibrator& calibrator, const CalibrationSettings& settings, CalibrationObserver* observer,
      const std::atomic<bool>* stop, const NoiseIdentification* noise);

  // Waits for the online data, checks them, resolves the noise and aligns;
  // false when the run ends here (take_result(): cancelled, or the error).
  bool prepare();
  int passes() const { return passes_; }
  enum class End { Complete, Stopped, Diverged };
  // Pass `pass` (0-based, in processing order) of the scheme.
  End pass(int pass);
  // The result of a run that ended at `end` after prepare().
  CalibrationResult finish(End end);
  CalibrationResult take_result() { return std::move(result_); }

 private:
  bool stopped() const { return stop_ && stop_->load(std::memory_order_relaxed); }
  bool finished() const {
    return !calibrator_.settings_.online || calibrator_.finished_.load(std::memory_order_acquire);
  }
  // Online the data arrive at the live rate: a short sleep while waiting.
  static void wait() { std::this_thread::sleep_for(std::chrono::milliseconds(2)); }

  bool wait_for_data();
  bool usable();
  bool count_first_pass();
  FilterSettings filter_settings();
  bool align(const FilterSettings& fs);
  bool step(std::size_t k, int pass, bool reverse);
  bool cross(std::size_t k, int pass);
  void record_history(double t_s, int pass);
  void report_progress(std::size_t i, double t_s);
  void summarise(int pass);
  void bias_temperature(FilterSettings& fs);
  void bias_temperature_sigma();
  void report_arrivals();

  const Calibrator& calibrator_;
  const CalibrationSettings& settings_;
  const SampleStore& s_;
  CalibrationObserver* observer_;
  const std::atomic<bool>* stop_;
  const NoiseIdentification* noise_;
  const bool backtracking_;
  const int rounds_, passes_;
  CalibrationResult result_;
  CalibrationProgress progress_;
  std::size_t n_ = 0;               // the samples the current pass covers
  std::size_t progress_every_ = 1;  // samples between progress reports (and stop polls)
  double dt_s_ = 0.0;               // the nominal sample interval
  double done_ = 0.0;               // samples processed by the completed passes
  std::optional<CalibrationFilter> filter_;
  BiasTemperatureVector prior_per_c_ = BiasTemperatureVector::Zero();  // of the coefficients estimated
};

Calibrator::Run::Run(const Calibrator& calibrator, const CalibrationSettings& settings,
                     CalibrationObserver* observer, const std::atomic<bool>* stop,
                     const NoiseIdentification* noise)
    : calibrator_(calibrator),
      settings_(settings),
      s_(calibrator.samples_),
      observer_(observer),
      stop_(stop),
      noise_(noise),
      backtracking_(settings_.scheme == Scheme::Backtracking),
      rounds_(backtracking_ ? std::max(1, settings_.rounds) : 1),
      passes_(backtracking_ ? 2 * rounds_ : 1) {
  progress_.rounds = rounds_;
}

bool Calibrator::Run::prepare() {
  if (!wait_for_data()) {
    result_.cancelled = true;
    return false;
  }
  if (!usable() || !count_first_pass()) return false;
  progress_every_ = std::max<std::size_t>(1, n_ / 500);
  dt_s_ = nominal_interval_s(s_);
  // A point per history interval and pass: growing, the vector copied and
  // faulted in megabytes at a time. A guess, so an interval too small for
  // it (a million points) is left to grow.
  const double points = (s_[n_ - 1].t_s - s_[0].t_s) / settings_.history_interval_s + 2.0;
  if (points < 1e6) result_.history.reserve(static_cast<std::size_t>(passes_ * points));
  const FilterSettings fs = filter_settings();
  progress_.phase = Phase::Alignment;
  if (observer_) observer_->on_progress(progress_);
  return align(fs);
}

// Online, until the data reach t_c (when set) or finish() is called; false
// when stopped meanwhile.
bool Calibrator::Run::wait_for_data() {
  if (!settings_.online) return true;
  const double t_c = settings_.t_c_s;
  while (!finished() && !(t_c > 0.0 && s_.size() > 0 && s_.back().t_s >= t_c)) {
    if (stopped()) return false;
    wait();
  }
  return true;
}

// The share of samples push() rejected, once all data are in (online with
// data still to come, there is no verdict).
bool Calibrator::Run::usable() {
  if (!finished()) return true;
  const std::lock_guard<std::mutex> lock(calibrator_.arrival_mutex_);
  const std::size_t rejected = calibrator_.rejected_count_, total = s_.size() + rejected;
  if (rejected * 100 <= total) return true;
  result_.error = "the data are not usable: " + std::to_string(rejected) + " of " + std::to_string(total) +
                  " samples are invalid, the first at " + calibrator_.rejected_.front();
  return false;
}

// The first pass covers the data up to t_c (online, when set), else all.
bool Calibrator::Run::count_first_pass() {
  n_ = s_.size();
  if (settings_.online && settings_.t_c_s > 0.0)
    while (n_ > 0 && s_[n_ - 1].t_s > settings_.t_c_s) --n_;
  if (n_ >= kMinSamples) return true;
  result_.error = "too few samples to calibrate (" + std::to_string(n_) + ")";
  return false;
}

// The filter's settings with the run's white noise: identified from the data
// unless settings or the unit set it (noise_identification.h).
FilterSettings Calibrator::Run::filter_settings() {
  result_.noise = resolve_noise(
      settings_, noise_ ? *noise_ : identify_noise(s_, n_, settings_.static_rate_threshold_rad_s));
  const NoiseReport& noise = result_.noise;
  // A triad the dwells do not resolve is said in the noise report; no dwell at all is a warning.
  if (settings_.noise_origin == NoiseOrigin::Defaults && settings_.identify_noise &&
      noise.identified.dwells.empty())
    result_.warnings.push_back(noise.identified.reason + "; the filter uses the default noise");
  FilterSettings fs = settings_.filter;
  fs.gyro_arw_rad_sqrt_s = noise.gyro_arw_rad_sqrt_s;
  fs.accel_vrw_m_s_sqrt_s = noise.accel_vrw_m_s_sqrt_s;
  if (fs.estimate_bias_temperature) bias_temperature(fs);
  return fs;
}

// The temperature of the data so far (online: at the start of the run) sets
// the coefficients' reference, its mean; a span too small to show them
// leaves them out, saying so.
void Calibrator::Run::bias_temperature(FilterSettings& fs) {
  SessionTemperature t;
  {
    const std::lock_guard<std::mutex> lock(calibrator_.arrival_mutex_);
    t = calibrator_.temperature_.result();
  }
  char buf[200];
  if (!t.known())
    std::snprintf(buf, sizeof buf, "the data carry no temperature");
  else if (!(t.span_c() >= kMinBiasTemperatureSpanC))
    std::snprintf(buf, sizeof buf, "the temperature spans only %.2f degC (%.1f needed)", t.span_c(),
                  kMinBiasTemperatureSpanC);
  else
    buf[0] = '\0';
  if (buf[0]) {
    fs.estimate_bias_temperature = false;
    result_.warnings.push_back(std::string(buf) +
                               ": the bias-temperature coefficients are not observable and not estimated");
    return;
  }
  fs.reference_temperature_c = t.mean_c;
  result_.bias_temperature.estimated = true;
  result_.bias_temperature.coefficients.reference_c = t.mean_c;
  prior_per_c_ << Vec3::Constant(fs.gyro_bias_per_c_prior_rad_s),
      Vec3::Constant(fs.accel_bias_per_c_prior_m_s2);
}

// Coarse alignment on the dwell that starts the first pass: at t_c (the end)
// for backtracking, at the start for the traditional scheme; the filter
// starts there.
bool Calibrator::Run::align(const FilterSettings& fs) {
  const double threshold = settings_.static_rate_threshold_rad_s;
  const std::size_t a = backtracking_ ? static_dwell_begin(s_, n_, threshold) : 0;
  const std::size_t b = backtracking_ ? n_ : static_dwell_end(s_, n_, threshold);
  if (b < a + 10) {
    result_.error = std::string("no static dwell at the ") + (backtracking_ ? "end" : "start") +
                    " of the data to align on (needed: at least 10 samples without gimbal motion)";
    return false;
  }
  const DwellAlignment alignment =
      align_on_dwell(s_, a, b, dt_s_, calibrator_.site_, settings_.initial_estimate, fs);
  result_.alignment_heading_sigma_rad = alignment.heading_sigma_rad;
  filter_.emplace(fs, calibrator_.site_, alignment.nav, settings_.initial_estimate, alignment.level_sigma_rad,
                  alignment.heading_sigma_rad,
                  backtracking_ ? TimeDirection::Reverse : TimeDirection::Forward);
  return true;
}

Calibrator::Run::End Calibrator::Run::pass(int pass) {
  const bool reverse = backtracking_ && pass % 2 == 0;
  filter_->set_direction(reverse ? TimeDirection::Reverse : TimeDirection::Forward);
  progress_.phase = reverse ? Phase::Reverse : Phase::Forward;
  progress_.round = pass / 2 + 1;
  // A later reverse pass covers the data there are when it starts; a
  // forward pass runs on as long as data arrive (online).
  if (reverse && pass > 0) n_ = s_.size();
  double next_history_s = reverse ? s_[n_ - 1].t_s : s_[0].t_s;
  for (std::size_t i = 0;; ++i) {
    if (reverse ? i == n_ : i >= n_) {
      if (reverse) break;
      while ((n_ = s_.size()) <= i && !finished()) {
        if (stopped()) return End::Stopped;
        wait();
      }
      if (i >= n_) break;
    }
    const std::size_t k = reverse ? n_ - 1 - i : i;
    if (!step(k, pass, reverse)) {
      result_.error = "filter diverged at t = " + std::to_string(s_[k].t_s) + " s: " + filter_->error();
      return End::Diverged;
    }
    const double t = reverse ? s_[k].t_s - dt_s_ : s_[k].t_s;
    if (reverse ? t <= next_history_s : t >= next_history_s) {
      record_history(t, pass);
      next_history_s += reverse ? -settings_.history_interval_s : settings_.history_interval_s;
    }
    if (i % progress_every_ == 0) {
      if (stopped()) return End::Stopped;
      report_progress(i, t);
    }
  }
  done_ += static_cast<double>(n_);
  summarise(pass);
  return End::Complete;
}

// Sample k through the filter, with the gap before it crossed where the
// direction meets it: before the sample forward, after it in reverse. False
// when the filter diverged.
bool Calibrator::Run::step(std::size_t k, int pass, bool reverse) {
  const bool gap = gap_before_s(s_, k, dt_s_) > 0.0;
  if (!reverse && gap && !cross(k, pass)) return false;
  const ImuSample sample = s_[k];
  if (!filter_->process(sample.dtheta_rad, sample.dv_m_s, dt_s_, sample.temperature_c)) return false;
  return !(reverse && gap) || cross(k, pass);
}

// The gap before sample k (gap_crossing.h); the first pass says where it
// assumed the gimbal at rest.
bool Calibrator::Run::cross(std::size_t k, int pass) {
  const GapCrossing crossing = cross_gap(*filter_, s_, k, dt_s_);
  if (crossing == GapCrossing::AssumingRest && pass == 0)
    result_.warnings.push_back("gap of " + std::to_string(gap_before_s(s_, k, dt_s_)) +
                               " s after t = " + std::to_string(s_[k - 1].t_s) +
                               " s crossed without encoder angles, assuming the gimbal stood still");
  return crossing != GapCrossing::Diverged;
}

void Calibrator::Run::record_history(double t, int pass) {
  const CalibrationFilter& filter = *filter_;
  HistoryPoint h;
  h.t_s = t;
  h.pass = pass;
  h.direction = filter.direction();
  h.estimate.head<idx::CALIB>() = filter.last_correction().head<idx::CALIB>();
  h.estimate.segment<kNumCalibParams>(idx::CALIB) = filter.estimate().to_vector();
  h.estimate[idx::ACCEL_DELAY] = filter.estimate().accel_delay_s;
  h.estimate.segment<6>(idx::BIAS_TEMP) = filter.bias_per_c();
  h.sigma = sigma_of(filter.covariance());
  result_.history.push_back(h);
  if (observer_) observer_->on_history(h);
}

// Sample i of the current pass, at t, processed.
void Calibrator::Run::report_progress(std::size_t i, double t) {
  if (!observer_) return;
  const double total = static_cast<double>(passes_) * static_cast<double>(s_.size());
  progress_.fraction = std::min(1.0, (done_ + static_cast<double>(i)) / total);
  progress_.data_time_s = t;
  progress_.behind_s = s_.back().t_s - t;
  observer_->on_progress(progress_);
}

void Calibrator::Run::summarise(int pass) {
  const auto nis = filter_->take_nis();
  PassSummary summary;
  summary.round = pass / 2 + 1;
  summary.direction = filter_->direction();
  summary.measurements = nis.count;
  summary.mean_nis = nis.count ? nis.sum / nis.count : 0.0;
  for (int row = 0; row < kMeasurementRows; ++row)
    summary.row_nis[row] = nis.count ? nis.row_sum[row] / nis.count : 0.0;
  summary.estimate = filter_->estimate();
  result_.passes.push_back(summary);
  if (pass != 0) return;
  result_.sigma = calibration_sigma_of(filter_->covariance());
  if (result_.bias_temperature.estimated) bias_temperature_sigma();
}

void Calibrator::Run::bias_temperature_sigma() {
  const BiasTemperatureVector sigma = sigma_of(filter_->covariance()).segment<6>(idx::BIAS_TEMP);
  BiasTemperatureResult& b = result_.bias_temperature;
  b.sigma_per_c.gyro_bias = sigma.head<3>();
  b.sigma_per_c.accel_bias = sigma.tail<3>();
  for (int i = 0; i < 6; ++i) b.determined[i] = sigma[i] < 0.5 * prior_per_c_[i];
}

void Calibrator::Run::report_arrivals() {
  const std::lock_guard<std::mutex> lock(calibrator_.arrival_mutex_);
  result_.temperature = calibrator_.temperature_.result();
  for (const std::string& r : calibrator_.rejected_) result_.warnings.push_back("sample rejected at " + r);
  if (calibrator_.rejected_count_ > calibrator_.rejected_.size())
    result_.warnings.push_back("and " +
                               std::to_string(calibrator_.rejected_count_ - calibrator_.rejected_.size()) +
                               " more samples rejected");
}

// A completed and a stopped run are filled in alike: the filter's state where
// it ended, the reported sigma after the first complete pass (the current
// covariance when none completed), the samples rejected and the sigma
// against the data. A diverged run keeps its error and what led to it.
CalibrationResult Calibrator::Run::finish(End end) {
  if (end == End::Diverged) return take_result();
  const CalibrationFilter& filter = *filter_;
  result_.ok = end == End::Complete;
  result_.cancelled = end == End::Stopped;
  result_.estimate = filter.estimate();
  result_.filter_sigma = calibration_sigma_of(filter.covariance());
  if (result_.passes.empty()) result_.sigma = result_.filter_sigma;
  result_.final_nav = filter.nav();
  if (result_.bias_temperature.estimated) {
    BiasTemperatureResult& b = result_.bias_temperature;
    if (result_.passes.empty()) bias_temperature_sigma();
    b.coefficients.per_c.gyro_bias = filter.bias_per_c().head<3>();
    b.coefficients.per_c.accel_bias = filter.bias_per_c().tail<3>();
    static const char* const names[6] = {"gyro x",          "gyro y",          "gyro z",
                                         "accelerometer x", "accelerometer y", "accelerometer z"};
    for (int i = 0; i < 6; ++i)
      if (!b.determined[i])
        result_.warnings.push_back(std::string("the ") + names[i] +
                                   " bias-temperature coefficient is not determined by the data (its sigma is"
                                   " above half its prior): it is not a measurement");
  }
  report_arrivals();
  std::vector<PassNis> nis;
  for (const PassSummary& p : result_.passes) nis.push_back({p.velocity_nis(), p.position_nis()});
  const NoiseReport& noise = result_.noise;
  result_.consistency =
      check_consistency(noise.identified, noise.gyro_arw_rad_sqrt_s, noise.accel_vrw_m_s_sqrt_s, nis,
                        settings_.filter.meas_velocity_sigma_m_s, settings_.filter.meas_position_sigma_m);
  if (result_.ok) {
    progress_.fraction = 1.0;
    if (observer_) observer_->on_progress(progress_);
  }
  return take_result();
}

CalibrationResult Calibrator::run_with(const CalibrationSettings& settings, CalibrationObserver* observer,
                                       const std::atomic<bool>* stop,
                                       const NoiseIdentification* noise) const {
  Run job(*this, settings, observer, stop, noise);
  if (!job.prepare()) return job.take_result();
  Run::End end = Run::End::Complete;
  for (int pass = 0; pass < job.passes() && end == Run::End::Complete; ++pass) end = job.pass(pass);
  return job.finish(end);
}

// The run, and the model check's calibration of the same data beside it
// (model_check.h): offline on the second core while the run works, online
// once the data are all in. A drift left to the data and found there is
// calibrated again with the biases drifting at the default strengths.
CalibrationResult Calibrator::run(CalibrationObserver* observer, const std::atomic<bool>* stop) const {
  const FilterSettings& fs = settings_.filter;
  CalibrationSettings extended = settings_;
  extended.filter = extended_model(fs);
  extended.online = false;
  // The check reads the estimate and sigma, never the convergence history.
  extended.history_interval_s = std::numeric_limits<double>::infinity();
  const bool check = settings_.check_model && (!fs.estimate_accel_delay || !fs.drifts());
  // Offline the check runs beside the run, on the same samples: the noise
  // is identified once, for both.
  const bool beside = check && !settings_.online;
  std::optional<NoiseIdentification> identified;
  if (beside) identified = identify_noise(samples_, samples_.size(), settings_.static_rate_threshold_rad_s);
  const NoiseIdentification* noise = identified ? &*identified : nullptr;
  const auto run_extended = [this, &extended, stop, noise] {
    return run_with(extended, nullptr, stop, noise);
  };
  std::future<CalibrationResult> checked;
  if (beside) checked = std::async(std::launch::async, run_extended);
  CalibrationResult result = run_with(settings_, observer, stop, noise);
  if (!check || (!result.ok && !checked.valid())) return result;
  const CalibrationResult x = checked.valid() ? checked.get() : run_extended();
  if (!result.ok) return result;
  if (!x.ok) {
    result.warnings.push_back("the model check could not be made: " +
                              (x.error.empty() ? std::string("stopped") : x.error));
    return result;
  }
  result.model_check = check_model(fs, result.estimate, result.sigma, x.estimate, x.sigma);
  ModelCheck& c = result.model_check;
  if (!fs.drift_from_data() || !c.drift_failed() || c.delay_failed()) return result;
  CalibrationSettings drifting = settings_;
  drifting.online = false;
  drifting.filter.gyro_bias_drift_rad_s_sqrt_s = default_gyro_bias_drift_rad_s_sqrt_s();
  drifting.filter.accel_bias_drift_m_s2_sqrt_s = default_accel_bias_drift_m_s2_sqrt_s();
  CalibrationResult d = run_with(drifting, nullptr, stop, noise);
  if (!d.ok) return result;  // the constant-bias run, rejected by its check
  d.model_check = c;
  d.model_check.passed = true;
  d.model_check.drift_found = true;
  d.warnings.push_back(c.reason +
                       ": the biases are estimated as random walks of the default strengths "
                       "and reported as they are at the end of the session");
  d.model_check.reason.clear();
  return d;
}

}  // namespace rinscal
