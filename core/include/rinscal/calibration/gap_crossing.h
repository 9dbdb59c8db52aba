#pragma once
// How the calibration filter crosses a gap in the data (docs/design.md: never
// integrate across a gap). A short gap (dropped samples) is filled with raw
// increments interpolated between its neighbours, which then go through the
// compensation and the filter like any sample. A longer one is crossed with
// what the gimbal encoders say happened in it: their 20 arcsec, and the
// lever-arm motion (10 cm/s, 10 cm) of a turning gimbal, go into the
// covariance. Without encoders the gimbal is taken to have stood still,
// which holds in a dwell; the caller says so.

#include <cstddef>

#include "rinscal/calibration/calibration_filter.h"
#include "rinscal/io/store/sample_store.h"

namespace rinscal {

// Gaps up to this long are filled by interpolation (dropped samples).
inline constexpr double kInterpolatedGapS = 0.05;

// Missing time before sample k beyond its own interval dt_s: 0 unless the
// step from sample k - 1 is a gap (is_gap, sample_gap.h).
double gap_before_s(const SampleStore& s, std::size_t k, double dt_s);

enum class GapCrossing {
  Interpolated,  // the missing samples filled in
  Encoders,      // bridged with the rotation the encoders show
  AssumingRest,  // bridged without encoder angles, the gimbal taken to stand still
  Diverged,      // the filter lost its covariance (filter.error() says how)
};

// Takes `filter`, in its current direction, across the gap before sample
// `after` of s (gap_before_s(s, after, dt_s) > 0): forward it stands after
// sample after - 1, in reverse after sample `after`.
GapCrossing cross_gap(CalibrationFilter& filter, const SampleStore& s, std::size_t after, double dt_s);

}  // namespace rinscal
