#pragma once
// Verification of a calibration by free inertial navigation on the static
// base (docs/design.md §5.11): a fine alignment on the log's initial
// static dwell, then the strapdown solution with the given compensation and
// no horizontal velocity or position updates, while the gimbal runs its
// rotation modulation. The vertical channel is held at the site's height (as
// an altimeter would; pure inertial height diverges within minutes and
// would drag the horizontal solution with it). The errors of the rotation centre against the known site, and
// of the base attitude, over time; the radial error growth in nmi/h; and,
// beside them, what the sensor white noise alone lets one expect (the
// navigation error covariance propagated from the alignment's) and, given
// the parameters' covariance, what the calibration's own uncertainty adds
// (parameter_influence.h).
//
// Pushed sample by sample: memory holds the initial dwell (to align on) and
// the decimated error series, never the log.

#include <optional>
#include <string>
#include <vector>

#include <memory>

#include "rinscal/calibration/calibration_filter.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/io/log/imu_log.h"
#include "rinscal/io/store/sample_store.h"
#include "rinscal/verification/parameter_influence.h"

namespace rinscal {

struct VerificationSettings {
  // Noise (ARW, VRW) of the covariance prediction, the alignment's
  // measurement noise and rates. The noise follows the calibration's
  // precedence (resolve_noise): with noise_origin Defaults and
  // identify_noise, what the initial dwell's Allan deviation shows, per
  // triad, where that is usable; else as given. The covariance is updated at 10 Hz:
  // a 4-hour log takes 144 k updates, and at 20 deg/s a 0.1 s interval turns 2 deg, where the second-order
  // transition matrix is still exact to 1e-4.
  FilterSettings filter = [] {
    FilterSettings f = default_filter_settings();
    f.filter_rate_hz = 10.0;
    f.hold_calibration = true;
    return f;
  }();
  // As the calibration: a 0.1 s window whose mean rate exceeds this is gimbal motion.
  double static_rate_threshold_rad_s = 0.05 * 3.14159265358979323846 / 180.0;
  NoiseOrigin noise_origin = NoiseOrigin::Defaults;  // of filter's ARW and VRW
  bool identify_noise = true;
  double series_interval_s = 1.0;  // decimation of the error series
};

// The navigation errors at one time. Position and velocity are those of the
// rotation centre (the IMU solution moved back along the outer lever arm, as
// the calibration's measurement does), in ENU. The attitude error phi is of
// the base (C_n_b = C_n_I C_b_I^T with the encoder angles), defined as the
// filter's feedback: C_n_b = exp(phi x) C~_n_b; phi.z() is the heading error,
// positive when the computed heading lies east of the true one.
struct VerificationPoint {
  double t_s = 0.0;  // log time
  Vec3 position_error_m = Vec3::Zero();
  Vec3 velocity_error_m_s = Vec3::Zero();
  Vec3 attitude_error_rad = Vec3::Zero();
  double radial_error_m = 0.0;  // horizontal: hypot(east, north)
  // From the propagated covariance: sqrt(sigma_E^2 + sigma_N^2), the RMS radial
  // error the sensor white noise and the alignment explain, and the heading 1-sigma.
  double predicted_radial_rms_m = 0.0;
  double predicted_heading_sigma_rad = 0.0;
  // With the parameters' covariance: the same RMS with what their errors
  // add, sqrt(predicted_radial_rms_m^2 + trace(G C G^T)) (G the centre's
  // horizontal sensitivity, parameter_influence.h); 0 without one.
  double predicted_radial_rms_with_calibration_m = 0.0;
};

// The RMS radial error a prediction gives: at the last sample, the largest,
// and the slope through the origin as the measured drift's.
struct RadialPrediction {
  double final_radial_rms_m = 0.0;
  double max_radial_rms_m = 0.0;
  double drift_m_s = 0.0;
};

struct VerificationSummary {
  double navigation_s = 0.0;  // free navigation, from the end of the alignment
  double max_position_error_m = 0.0;
  double final_position_error_m = 0.0;  // radial, at the last sample
  // Radial error growth: the least-squares slope through the origin of the
  // radial error against the time since navigation started,
  // sum(r t) / sum(t^2) over the series. It uses the whole record, so the
  // 84-minute Schuler oscillation averages out and the figure does not
  // hinge on where the log ends (max error / duration would); m/s.
  double drift_m_s = 0.0;
  double max_velocity_error_m_s = 0.0;
  double final_heading_error_rad = 0.0;
  double max_heading_error_rad = 0.0;  // of |heading error|
  // The same slope over the predicted RMS radial error: the noise-limited expectation.
  double predicted_drift_m_s = 0.0;
  double predicted_final_radial_rms_m = 0.0;
  // The alignment, the white noise and the calibration's uncertainty
  // together; only with the parameters' covariance.
  std::optional<RadialPrediction> with_calibration;
};

struct VerificationResult {
  bool ok = false;
  std::string error;
  double alignment_s = 0.0;  // length of the dwell aligned on
  // 1-sigma after the fine alignment (its covariance).
  double alignment_level_sigma_rad = 0.0;
  double alignment_heading_sigma_rad = 0.0;
  // True: the attitude errors are against the base attitude the log declares
  // (metadata base_heading_deg, base_pitch_deg, base_roll_deg); false:
  // against the attitude at the end of the alignment, which leaves the
  // alignment's own error out.
  bool attitude_from_log = false;
  // The noise the prediction used and where it came from, with what the
  // initial dwell showed.
  NoiseReport noise;
  std::vector<VerificationPoint> series;  // every series_interval_s of navigation
  VerificationSummary summary;
};

// The base attitude a log declares in its metadata (deg keys above), if all three are there.
std::optional<Mat3> declared_base_attitude(const LogHeader& header);

class FreeNavigation {
 public:
  // rate_hz: the log's nominal rate (samples in rad and m/s, to_increments()).
  // C_n_b: the true base attitude, when known. covariance: of the
  // compensation's parameters, when known; the prediction then counts them.
  FreeNavigation(const Site& site, double rate_hz, const ImuErrors& compensation,
                 VerificationSettings settings, std::optional<Mat3> C_n_b = std::nullopt,
                 std::optional<ParameterCovariance> covariance = std::nullopt);

  void push(const ImuSample& s);
  // After the last sample: the result (ok false with the reason when the log
  // has no initial dwell, never moves after it, has a gap, or the filter failed).
  VerificationResult finish();

 private:
  Site site_;
  double dt_;
  ImuErrors compensation_errors_;
  Compensation compensation_;
  VerificationSettings settings_;
  std::optional<Mat3> C_n_b_;
  std::unique_ptr<SampleStore> dwell_;  // the samples up to the first motion, to align on; freed then
  std::size_t window_ = 1;
  std::optional<CalibrationFilter> filter_;
  std::optional<ParameterCovariance> covariance_;
  std::optional<ParameterInfluence> influence_;  // with covariance_, from the alignment on
  VerificationResult result_;
  std::optional<Mat3> C_n_b_reference_;  // C_n_b, or the attitude at the start of navigation
  double last_t_s_ = 0.0, nav_start_s_ = 0.0, next_point_s_ = 0.0;
  long samples_ = 0;
  double sum_rt_ = 0.0, sum_pt_ = 0.0, sum_ct_ = 0.0, sum_tt_ = 0.0;  // for the slopes

  void align();
  bool navigate(const ImuSample& s);
  // The parameters' influence through the sample the filter just took.
  void track(const ImuSample& s, bool horizontal);
  void add_point(const ImuSample& s);
};

}  // namespace rinscal
