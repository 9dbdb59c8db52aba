#pragma once
// One verification (docs/design.md §5.11): the log navigated twice in
// one pass, with the parameters under test and with the nominal model (no
// compensation), and the result as "rinscal-verify/1" JSON (docs/formats.md).
// The batch mode (--verify) and the window's verification view both run it.

#include <cstddef>
#include <limits>
#include <optional>
#include <string>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/nav/thermal_model.h"
#include "rinscal/verification/consistency.h"
#include "rinscal/verification/free_navigation.h"

namespace rinscal {

struct Verification {
  VerificationResult compensated;    // with the parameters
  VerificationResult uncompensated;  // the nominal model
  std::size_t samples = 0;
  double rate_hz = 0.0;
  double duration_s = 0.0;         // from the first sample to one interval past the last
  SessionTemperature temperature;  // of the samples with a plausible reading
  // The parameters followed the IMU temperature (a thermal model), sample by sample.
  bool thermal = false;
  // The compensated navigation against the calibration's uncertainty
  // (CannotJudge without the parameters' covariance, and for a thermal model).
  ConsistencyVerdict consistency;
};

class Verifier {
 public:
  // header: the log's (site, rate, raw units, declared base attitude).
  // covariance: the parameters', when known (diagonal_covariance of their
  // sigma); the compensated navigation's prediction then counts it.
  Verifier(const LogHeader& header, const ImuErrors& parameters, const VerificationSettings& settings,
           std::optional<ParameterCovariance> covariance = std::nullopt);
  // With the parameters of a thermal model at each sample's temperature: each
  // increment is compensated at its temperature and put back through the
  // error model at the reference (exact to the 1e-12 of Compensation, imu.h),
  // so that the navigation, and the alignment on the initial dwell, see a
  // unit at one temperature. A sample without a reading, or with one beyond
  // kMin/kMaxTemperatureC, keeps the last reading's; those before the first
  // reading are taken at the reference.
  Verifier(const LogHeader& header, const ThermalModel& thermal, const VerificationSettings& settings);

  // A sample as recorded (to_increments() is applied here).
  void push(const ImuSample& raw);
  std::size_t samples() const { return samples_; }
  // Log time from the first sample pushed to the newest.
  double span_s() const { return samples_ ? last_t_s_ - first_t_s_ : 0.0; }
  // After the last sample; either navigation's ok is false with its reason
  // when the log cannot be navigated.
  Verification finish();

 private:
  LogHeader header_;
  FreeNavigation with_, without_;
  std::optional<ThermalModel> thermal_;
  double thermal_at_c_ = std::numeric_limits<double>::quiet_NaN();  // of thermal_compensation_
  Compensation thermal_compensation_;
  SessionTemperatureAccumulator temperature_;
  std::size_t samples_ = 0;
  double first_t_s_ = 0.0, last_t_s_ = 0.0;
};

// params_name says which parameters were verified ("session 3 of lab.sqlite");
// verdict: evaluate_drift of the compensated drift. The consistency is v's.
std::string verification_to_json(const Verification& v, const std::string& params_name,
                                 const DriftVerdict& verdict);

}  // namespace rinscal
