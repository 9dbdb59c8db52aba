#pragma once
// The calibration schemes over stored samples (paper Section 4, Figure 2;
// docs/design.md §5.5): backtracking (reverse pass from t_c to the start, then a
// forward pass, keeping the filter state; optionally more rounds) and the
// traditional single forward pass. Driven by pushed samples, reporting
// through a plain observer, cancellable.

#include <array>
#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include "rinscal/calibration/calibration_filter.h"
#include "rinscal/calibration/model_check.h"
#include "rinscal/calibration/noise_identification.h"
#include "rinscal/io/store/sample_store.h"
#include "rinscal/nav/thermal.h"

namespace rinscal {

enum class Scheme { Backtracking, Traditional };
enum class Phase { Alignment, Reverse, Forward };

struct CalibrationSettings {
  Scheme scheme = Scheme::Backtracking;
  // Backtracking rounds (reverse + forward each). 3 by measurement
  // (docs/accuracy.md, "Rounds"): round 2 and 3 remove most of the
  // linearisation error that the first leaves; a fourth gains little.
  int rounds = 3;
  FilterSettings filter = default_filter_settings();
  ImuErrors initial_estimate;       // the compensation before calibration
  double history_interval_s = 1.0;  // decimation of the convergence history
  // A window of 0.1 s whose mean rate exceeds this is gimbal motion; the
  // alignments use the static dwells at the start and at t_c.
  double static_rate_threshold_rad_s = 0.05 * 3.14159265358979323846 / 180.0;
  // Online (paper Section 4): samples keep arriving while run() works. The
  // reverse pass starts once the data reach t_c_s (0: when finish() is
  // called), the forward pass then catches up with the live data and ends
  // when finish() has been called and every sample is processed.
  bool online = false;
  double t_c_s = 0.0;
  // Where filter.gyro_arw_rad_sqrt_s and filter.accel_vrw_m_s_sqrt_s came
  // from. Left at Defaults with identify_noise, run() replaces them by the
  // white noise identified from the data's static dwells (noise_identification.h).
  NoiseOrigin noise_origin = NoiseOrigin::Defaults;
  bool identify_noise = true;
  // The model check (model_check.h): a second calibration of the data with
  // the delay and the drift the filter settings leave out. Off only where a
  // test needs the run alone.
  bool check_model = true;
};

// The noise a run's filter used, where it came from, and what the data showed.
struct NoiseReport {
  NoiseOrigin gyro_origin = NoiseOrigin::Defaults;   // of gyro_arw_rad_sqrt_s
  NoiseOrigin accel_origin = NoiseOrigin::Defaults;  // of accel_vrw_m_s_sqrt_s
  double gyro_arw_rad_sqrt_s = 0.0;
  double accel_vrw_m_s_sqrt_s = 0.0;
  NoiseIdentification identified;
};

// The white noise a run's filter uses, per triad, and where it came from:
// settings.filter's own noise with settings.noise_origin, unless that is
// Defaults with identify_noise, where a triad takes what `identified` shows
// when it is usable, or (with UnpinnedNoise::Taken, a calibration's
// conservative choice) when one of its axes shows beyond doubt more noise
// than the configured one without pinning it down (shows_more_noise). run()
// calls it with the data's identification; the GUI calls it to show
// beforehand what a run will use.
enum class UnpinnedNoise { Taken, Ignored };
NoiseReport resolve_noise(const CalibrationSettings& settings, NoiseIdentification identified,
                          UnpinnedNoise unpinned = UnpinnedNoise::Taken);

struct CalibrationProgress {
  Phase phase = Phase::Alignment;
  int round = 1, rounds = 1;
  double fraction = 0.0;  // of the whole job, 0..1 (online: of the data so far)
  double data_time_s = 0.0;
  double behind_s = 0.0;  // newest sample time minus the filter's time (online catching up)
};

struct HistoryPoint {
  double t_s = 0.0;
  int pass = 0;  // 0-based, in processing order
  TimeDirection direction = TimeDirection::Forward;
  StateVector estimate;  // navigation: last fed-back correction; calibration: the estimate
  StateVector sigma;     // sqrt(diag P)
};

inline constexpr int kMeasurementRows = 6;  // velocity and position of the rotation centre

struct PassSummary {
  int round = 1;
  TimeDirection direction = TimeDirection::Forward;
  long measurements = 0;
  double mean_nis = 0.0;  // at most kMeasurementRows for a consistent filter
  // Per row (velocity east, north, up; latitude, longitude, height) the mean of
  // z_i^2 / S_ii: about 1 where that row's noise is sized to the data.
  std::array<double, kMeasurementRows> row_nis{};
  double velocity_nis() const { return (row_nis[0] + row_nis[1] + row_nis[2]) / 3.0; }
  double position_nis() const { return (row_nis[3] + row_nis[4] + row_nis[5]) / 3.0; }
  ImuErrors estimate;  // at the end of the pass
};

// The biases' temperature coefficients of a run with
// FilterSettings::estimate_bias_temperature (docs/filter.md, "Bias
// temperature"): b(T) = b + k (T - reference_c), where b is the reported
// bias, the bias at the reference (the session's mean temperature).
struct BiasTemperatureResult {
  // The run estimated them: asked for, and the session's temperature spans
  // at least kMinBiasTemperatureSpanC (otherwise a warning says why not).
  bool estimated = false;
  ThermalCoefficients coefficients;  // reference_c; per_c.gyro_bias and per_c.accel_bias (SI per degC)
  ImuErrors sigma_per_c;             // their 1-sigma, in the same two members (after the first pass)
  // Per coefficient, gyro x y z then accelerometer x y z: the data pin it
  // down (its sigma below half its prior); those that are not are named in
  // the result's warnings.
  std::array<bool, 6> determined{};
};

// Below this temperature span (degC) the coefficients cannot be told from
// the biases themselves: at the default priors, k * span would stay under
// the bias's own sigma (0.01 deg/h/degC x 2 degC = 0.02 deg/h).
inline constexpr double kMinBiasTemperatureSpanC = 2.0;

struct CalibrationResult {
  bool ok = false;
  bool cancelled = false;
  std::string error;
  ImuErrors estimate;
  // Reported 1-sigma: the filter covariance after the first complete pass,
  // when the data had been used once (later passes reuse the same data and
  // make P optimistic; docs/filter.md).
  ImuErrors sigma;
  ImuErrors filter_sigma;  // the final covariance as the filter has it
  std::vector<PassSummary> passes;
  std::vector<HistoryPoint> history;
  NavState final_nav;
  double alignment_heading_sigma_rad = 0.0;
  std::vector<std::string> warnings;  // e.g. gaps crossed on an assumption
  NoiseReport noise;
  Consistency consistency;         // the sigma against the data (noise_identification.h)
  ModelCheck model_check;          // the data against the error model (model_check.h)
  SessionTemperature temperature;  // of the samples calibrated (thermal.h)
  BiasTemperatureResult bias_temperature;
};

// End of the static dwell that starts samples [0, n), from the data itself
// (a 0.1 s window whose mean rate exceeds threshold is motion), one window
// before the first motion; n when nothing moves.
std::size_t static_dwell_end(const SampleStore& s, std::size_t n, double threshold_rad_s);

// Where a filter starts: the coarse alignment on the static dwell [a, b)
// with the samples compensated by `estimate`, the IMU centre placed on the
// outer lever arm from the site, and the expected 1-sigma level and heading
// errors from fs's a-priori biases and noise (the calibration's and the
// verification's alignment).
struct DwellAlignment {
  NavState nav;
  double level_sigma_rad = 0.0;
  double heading_sigma_rad = 0.0;
};
// Those expected 1-sigma level and heading errors for a dwell of dwell_s
// seconds: the a-priori horizontal accelerometer and gyro biases and the
// white noise averaged over the dwell (also what the path designer's
// prediction starts from, observability.h).
void alignment_sigmas(const FilterSettings& fs, const Site& site, double dwell_s, double& level_sigma_rad,
                      double& heading_sigma_rad);
DwellAlignment align_on_dwell(const SampleStore& s, std::size_t a, std::size_t b, double dt_s,
                              const Site& site, const ImuErrors& estimate, const FilterSettings& fs);

class CalibrationObserver {
 public:
  virtual ~CalibrationObserver() = default;
  virtual void on_progress(const CalibrationProgress&) {}
  virtual void on_history(const HistoryPoint&) {}
};

class Calibrator {
 public:
  // Fewer samples than this cannot be calibrated (run() fails saying so).
  static constexpr std::size_t kMinSamples = 100;
  Calibrator(const Site& site, CalibrationSettings settings);

  // From one producer thread, also while run() works (online). Samples that
  // cannot be real (non-finite values, time not increasing, a rate above
  // 1000 deg/s or a specific force above 50 g) are kept out of the store:
  // they become a gap, crossed like any other, and the result reports each
  // with its time. A log with more than 1 % of them is rejected.
  void push(const ImuSample& s);
  // No more samples will come (online: lets the forward pass end).
  void finish() { finished_.store(true, std::memory_order_release); }
  const SampleStore& samples() const { return samples_; }

  // Runs the scheme over the samples: offline everything pushed so far,
  // online as described in CalibrationSettings. `stop`, when set, is polled
  // between samples; a stopped run returns cancelled with what it had.
  CalibrationResult run(CalibrationObserver* observer = nullptr,
                        const std::atomic<bool>* stop = nullptr) const;

 private:
  class Run;  // one run() through its phases
  CalibrationResult run_with(const CalibrationSettings& settings, CalibrationObserver* observer,
                             const std::atomic<bool>* stop, const NoiseIdentification* noise = nullptr) const;

  Site site_;
  CalibrationSettings settings_;
  SampleStore samples_;
  std::atomic<bool> finished_{false};
  // What push() notes beyond the store: the samples it kept out, and the
  // temperature of those it kept.
  mutable std::mutex arrival_mutex_;
  std::vector<std::string> rejected_;  // "t = ... s: why", in arrival order
  std::size_t rejected_count_ = 0;
  SessionTemperatureAccumulator temperature_;
};

}  // namespace rinscal
