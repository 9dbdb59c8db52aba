#pragma once
// The white noise the filter assumes, and where it came from (docs/design.md §5.8).
// The process noise sets the reported sigma, and the
// verdict rests on that sigma, so it is taken, in this order of precedence,
// from: the user's settings, what a connected unit declares, what the log's
// own static dwells show (Allan deviation, rinscal/noise/allan.h), and only
// then the defaults.

#include <array>
#include <string>
#include <vector>

#include "rinscal/io/store/sample_store.h"
#include "rinscal/noise/allan.h"

namespace rinscal {

// Ascending precedence.
enum class NoiseOrigin { Defaults, Identified, Unit, Settings };
// "defaults", "identified", "unit", "settings" (the JSON and archive spelling).
const char* noise_origin_name(NoiseOrigin origin);

// What the static dwells of a log say about its noise.
struct NoiseIdentification {
  // Per triad: the white noise of its three axes is known to kMaxWhiteRelativeSigma
  // and the fitted terms describe the curve (chi2 per degree of freedom at most kMaxFitChi2).
  bool gyro_usable = false, accel_usable = false;
  std::string reason;  // when a triad is not usable: why, for the user
  bool usable() const { return gyro_usable && accel_usable; }
  std::vector<StaticInterval> dwells;
  double static_s = 0.0;  // length of the dwells, summed
  AllanCurve curve;
  std::array<NoiseTerms, kNumNoiseAxes> terms{};
  // The filter's process noise is isotropic (C_n_I rotates it, docs/filter.md),
  // so it takes the noisiest axis of each triad: no axis is then optimistic.
  double gyro_arw_rad_sqrt_s = 0.0;
  double accel_vrw_m_s_sqrt_s = 0.0;
};

// A dwell shorter than this is not used (too few clusters at tau = 1 s), s.
inline constexpr double kMinDwellS = 10.0;
// The white noise of every axis must be known to this relative 1-sigma, by a
// fit that describes the curve (a misfit above kMaxFitChi2 per degree of
// freedom: the curve has a shape the four terms do not, e.g. the pattern of
// undithered pulse output).
inline constexpr double kMaxWhiteRelativeSigma = 0.1;
inline constexpr double kMaxFitChi2 = 3.0;

// The 1-sigma of axis's identified white noise: the fit's, scaled by the
// square root of its misfit (chi2 per degree of freedom) where that is above
// 1. A fit whose residuals are k times the Allan deviation's own error knows
// its terms k times less well than its covariance says (the Birge ratio):
// undithered pulse output leaves each attitude's rate a pattern of its own,
// and a few dwells' curve fitted with it gives a white noise several times
// the truth with a fit sigma of 10 % (docs/accuracy.md, "Path design").
double white_noise_sigma(const NoiseTerms& terms);

// Whether axis (0-5) shows, beyond 2 white_noise_sigma, more white noise than
// filter_noise: by over kMaxNoiseExcess where the fit describes the curve,
// by over kMaxNoiseExcessPoorFit where it does not (undithered pulse output
// biases the white noise of such a fit upwards, by 1.6 times seen at 100 Hz
// with 0.2-arcsec quanta on Table 2, 3.8-5.5 times at 1000 Hz on two dwells).
bool shows_more_noise(const NoiseIdentification& id, int axis, double filter_noise);

// The still parts of samples [0, n): 0.1-s windows whose mean rate stays
// under static_rate_threshold_rad_s (the calibrator's own test of gimbal
// motion), each run trimmed by settle_s at both ends (the gimbal settling)
// and kept when at least kMinDwellS long.
std::vector<StaticInterval> static_dwells(const SampleStore& s, std::size_t n,
                                          double static_rate_threshold_rad_s, double settle_s = 1.0);

// The Allan deviation of samples [0, n) over their static dwells, its fitted
// terms and the white noise the filter would take from it.
NoiseIdentification identify_noise(const SampleStore& s, std::size_t n, double static_rate_threshold_rad_s);

// Whether a run's reported sigma agrees with its own data (docs/design.md §5.8:
// never accept on a sigma that the data contradict).
struct Consistency {
  bool ok = true;
  std::vector<std::string> problems;  // each for the user, with its figures
};

// The innovations of a consistent filter are no larger than it predicts: the
// mean normalised innovation squared per measurement row is at most 1 (less
// when the measurement noise is sized above the base's motion,
// docs/filter.md). Above this a pass is inconsistent, checked on the
// velocity rows and on the position rows apart: the zero-velocity rows are
// what a vibrating base shows in, and averaged with the position rows (which
// read near 0) they would hide it.
inline constexpr double kMaxNisPerRow = 1.5;
// The white noise the data show must not exceed the filter's by more than
// this factor at 2 sigma of the identification.
inline constexpr double kMaxNoiseExcess = 1.25;
inline constexpr double kMaxNoiseExcessPoorFit = 2.0;

// One pass's mean NIS per row: of the three velocity rows, of the three position rows.
struct PassNis {
  double velocity = 0.0, position = 0.0;
};

// Checks, per triad, the filter's white noise against what the data show
// (where the fit describes the curve), and every pass's NIS per row against
// the measurement noise the filter assumed (named in the problem, with the
// size the innovations ask for).
Consistency check_consistency(const NoiseIdentification& identified, double gyro_arw_rad_sqrt_s,
                              double accel_vrw_m_s_sqrt_s, const std::vector<PassNis>& passes,
                              double meas_velocity_sigma_m_s, double meas_position_sigma_m);

}  // namespace rinscal
