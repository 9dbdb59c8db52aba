#pragma once
// Overlapping Allan deviation of the six IMU axes from the static parts of a
// log, and the noise terms fitted to it: IEEE Std 952-1997 Annex C (gyros),
// IEEE Std 1293-1998 (accelerometers). SI throughout; the edges convert with
// rinscal/math/units.h.
//
// The samples are increments, so their cumulative sum is the integrated angle
// or velocity theta(t) and the overlapping Allan variance at tau = m tau0 is
//   sigma^2(tau) = 1 / (2 tau^2 (N - 2m)) sum_k (theta_{k+2m} - 2 theta_{k+m} + theta_k)^2
// over the N points theta_0..theta_{N-1} of one static dwell, expressed as a
// rate deviation (rad/s, m/s^2). Each dwell is taken on its own, because
// gravity and Earth rate project differently on the axes in each attitude, and
// the dwells are combined per tau weighted by their number of terms N - 2m.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <future>
#include <utility>
#include <vector>

#include "rinscal/gimbal/path.h"
#include "rinscal/nav/imu.h"

namespace rinscal {

inline constexpr int kNumNoiseAxes = 6;  // gyro x, y, z, then accelerometer x, y, z

// A still interval of the session. A sample belongs to it when its whole
// interval (t_s - tau0, t_s] lies inside [t0_s, t1_s].
struct StaticInterval {
  double t0_s = 0.0;
  double t1_s = 0.0;
};

// The dwells of a path over [0, session_s]: the gaps between its rotations,
// each rotation widened by settle_s on both sides (the gimbal settling, and
// the offset between the commanded and the logged time). Empty gaps are dropped.
std::vector<StaticInterval> static_intervals(const RotationPath& path, double session_s,
                                             double settle_s = 1.0);

// The samples' mean sample interval (uniform sampling assumed), s; 0 for
// fewer than two samples. Samples: anything with size() and operator[] giving
// an ImuSample (std::vector<ImuSample>, SampleStore).
template <class Samples>
double mean_sample_interval_s(const Samples& samples) {
  const std::size_t n = samples.size();
  return n < 2 ? 0.0 : (samples[n - 1].t_s - samples[0].t_s) / static_cast<double>(n - 1);
}

// A whole static log as one interval.
template <class Samples>
StaticInterval whole_log_interval(const Samples& samples) {
  if (samples.size() < 2) return {};
  return {samples[0].t_s - mean_sample_interval_s(samples), samples[samples.size() - 1].t_s};
}

struct AllanOptions {
  int points_per_octave = 1;  // cluster sizes m = round(2^(j / points_per_octave)), j = 0, 1, ...
};

struct AllanPoint {
  int m = 0;              // cluster length, samples
  double tau_s = 0.0;     // m tau0
  double clusters = 0.0;  // overlapping terms, sum over dwells of N - 2m
  // Independent clusters, sum over the contributing dwells of n / m (n
  // increments in the dwell); a dwell shorter than 2 tau contributes nothing.
  double independent_clusters = 0.0;
  // 1-sigma relative error of the deviation, 1 / sqrt(2 sum(n / m - 1))
  // (IEEE 952 Annex C), n / 2 for n / m at m = 1. For the overlapping
  // estimator it is about right for rate random walk and conservative for
  // white and quantization noise.
  double relative_error = 0.0;
  std::array<double, kNumNoiseAxes> adev{};  // rad/s (gyro), m/s^2 (accel)
};

struct AllanCurve {
  double sample_interval_s = 0.0;  // tau0
  std::vector<AllanPoint> points;  // ascending tau; empty when no dwell holds 2 samples
};

namespace detail {

// The sums of squared second differences per cluster size and axis, added
// one dwell and axis at a time.
class AllanSums {
 public:
  // dwell_lengths: increments per dwell, in the order add() will see them.
  AllanSums(double sample_interval_s, std::vector<std::size_t> dwell_lengths, int points_per_octave);
  // theta: the integrated increments of one dwell and axis, theta(0) = 0.
  // Different axes may be added from different threads at once.
  void add(int axis, const Eigen::VectorXd& theta);
  AllanCurve curve() const;

 private:
  double tau0_;
  std::vector<std::size_t> lengths_;
  std::vector<int> m_;
  std::vector<std::array<double, kNumNoiseAxes>> sum_sq_;
};

inline double increment(const ImuSample& s, int axis) {
  return axis < 3 ? s.dtheta_rad[axis] : s.dv_m_s[axis - 3];
}

// The first index in [0, size) whose t_s is above t_s_bound (samples sorted by time).
template <class Samples>
std::size_t first_after(const Samples& samples, double t_s_bound) {
  std::size_t lo = 0, hi = samples.size();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (samples[mid].t_s > t_s_bound)
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}

// Cumulative sums of the three axes of a triad (0: gyros, 1: accelerometers)
// over samples [begin, end), each axis's mean increment removed first, in
// one pass over the samples for the means and one for the sums. The second
// difference cancels a linear trend exactly, so removing the mean rate
// changes nothing in exact arithmetic; but theta then stays a random walk
// near zero instead of growing with gravity or Earth rate. Otherwise a
// dwell of 1800 s under gravity ends at 17.6 km/s, where a double resolves
// 3.6e-12 m/s: every point would carry a rounding error of 1e-5 of a
// 1-ug/sqrt(Hz) accelerometer's 1-ms velocity noise, and far more for a
// quieter sensor, a denser sampling or a smaller residual signal. The means
// and the running sums are kept in long double as well.
template <class Samples>
void integrate_triad(const Samples& samples, std::size_t begin, std::size_t end, int triad,
                     std::array<Eigen::VectorXd, 3>& theta) {
  const int first = 3 * triad;
  std::array<long double, 3> mean{}, sum{};
  for (std::size_t k = begin; k < end; ++k) {
    const ImuSample s = samples[k];
    for (int i = 0; i < 3; ++i) mean[i] += increment(s, first + i);
  }
  for (int i = 0; i < 3; ++i) {
    mean[i] /= static_cast<long double>(end - begin);
    theta[i].resize(static_cast<Eigen::Index>(end - begin + 1));
    theta[i][0] = 0.0;
  }
  for (std::size_t k = begin; k < end; ++k) {
    const ImuSample s = samples[k];
    for (int i = 0; i < 3; ++i) {
      sum[i] += increment(s, first + i) - mean[i];
      theta[i][static_cast<Eigen::Index>(k - begin + 1)] = static_cast<double>(sum[i]);
    }
  }
}

}  // namespace detail

// Overlapping Allan deviation of every axis over the given dwells, combined
// per tau weighted by the number of terms. Samples as for mean_sample_interval_s,
// sorted by time.
template <class Samples>
AllanCurve allan_deviation(const Samples& samples, const std::vector<StaticInterval>& dwells,
                           const AllanOptions& options = {}) {
  const double tau0 = mean_sample_interval_s(samples);
  if (tau0 <= 0.0) return {};
  const double tol = 1e-6 * tau0;  // a sample ending exactly on an edge is inside despite rounding
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  std::vector<std::size_t> lengths;
  for (const StaticInterval& d : dwells) {
    const std::size_t begin = detail::first_after(samples, d.t0_s + tau0 - tol);
    const std::size_t end = detail::first_after(samples, d.t1_s + tol);
    if (end >= begin + 2) {
      ranges.emplace_back(begin, end);
      lengths.push_back(end - begin);
    }
  }
  if (ranges.empty()) return {};
  detail::AllanSums sums(tau0, lengths, options.points_per_octave);
  const auto add_triad = [&](int triad) {
    std::array<Eigen::VectorXd, 3> theta;
    for (const auto& [begin, end] : ranges) {
      detail::integrate_triad(samples, begin, end, triad, theta);
      for (int i = 0; i < 3; ++i) sums.add(3 * triad + i, theta[i]);
    }
  };
  // The accelerometers on a second core: each axis is summed on its own,
  // and a calibration waits for its noise before its first sample.
  auto accelerometers = std::async(std::launch::async, add_triad, 1);
  add_triad(0);
  accelerometers.get();
  return sums.curve();
}

// A whole static log.
template <class Samples>
AllanCurve allan_deviation(const Samples& samples, const AllanOptions& options = {}) {
  return allan_deviation(samples, {whole_log_interval(samples)}, options);
}

// One fitted noise term, SI.
struct NoiseTerm {
  double value = 0.0;  // 0 when not significant (white noise: always the fitted value)
  // 1-sigma. Absent term: how large it could be and still be hidden by the
  // curve's scatter (the 1-sigma of its coefficient fitted in).
  double sigma = 0.0;
  bool significant = false;  // the squared coefficient exceeds twice its 1-sigma
};

// IEEE 952 Annex C terms of one axis; units gyro / accelerometer.
struct NoiseTerms {
  NoiseTerm quantization;  // Q: rad / m/s; sigma = sqrt(3) Q / tau
  NoiseTerm white;         // N (ARW / VRW): rad/sqrt(s) / m/s/sqrt(s) = m/s^2/sqrt(Hz); sigma = N / sqrt(tau)
  NoiseTerm bias_instability;  // B: rad/s / m/s^2; flat sigma = sqrt(2 ln2 / pi) B = 0.664 B
  NoiseTerm rate_random_walk;  // K: rad/s/sqrt(s) / m/s^2/sqrt(s); sigma = K sqrt(tau / 3)
  // The shortest tau fitted, s: shorter ones did not follow the four shapes.
  double first_tau_s = 0.0;
  // Of the fitted points about the model (log residuals in their error
  // bars): about 1 or below for a curve of the four shapes (the bars are
  // conservative), well above when the noise is of another kind (pulses
  // without dither on a slow rate) and the terms are not to be trusted.
  double chi2_per_dof = 0.0;
};

// The terms of one axis (0-5) fitted to the curve's octave points:
//   sigma^2(tau) = 3 Q^2 / tau^2 + N^2 / tau + (2 ln2 / pi) B^2 + K^2 tau / 3,
// by least squares with non-negative coefficients, weighted by the points'
// relative errors, from the shortest tau the model follows, dropping terms
// the data do not show. Each sigma is what the independent clusters at the
// taus that determine the term allow. All zero for a curve of no points.
NoiseTerms fit_noise_terms(const AllanCurve& curve, int axis);
std::array<NoiseTerms, kNumNoiseAxes> fit_noise_terms(const AllanCurve& curve);

// The Allan deviation the terms predict at tau_s, rate units.
double model_deviation(const NoiseTerms& terms, double tau_s);

}  // namespace rinscal
