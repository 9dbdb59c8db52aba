#pragma once
// One verification (docs/design.md §5.11): the log navigated twice in
// one pass, with the parameters under test and with the nominal model (no
// compensation), and the result as "rinscal-verify/1" JSON (docs/formats.md).
// The batch mode (--verify) and the window's verification view both run it.

#include <cstddef>
#include <string>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/verification/free_navigation.h"

namespace rinscal {

struct Verification {
  VerificationResult compensated;    // with the parameters
  VerificationResult uncompensated;  // the nominal model
  std::size_t samples = 0;
  double rate_hz = 0.0;
  double duration_s = 0.0;  // from the first sample to one interval past the last
};

class Verifier {
 public:
  // header: the log's (site, rate, raw units, declared base attitude).
  Verifier(const LogHeader& header, const ImuErrors& parameters, const VerificationSettings& settings);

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
  std::size_t samples_ = 0;
  double first_t_s_ = 0.0, last_t_s_ = 0.0;
};

// params_name says which parameters were verified ("session 3 of lab.sqlite");
// verdict: evaluate_drift of the compensated drift.
std::string verification_to_json(const Verification& v, const std::string& params_name,
                                 const DriftVerdict& verdict);

}  // namespace rinscal
