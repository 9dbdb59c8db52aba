#pragma once
// When samples are missing from an IMU stream: the one rule the log
// readers, the calibrator, the noise identification and free navigation
// share.

namespace rinscal {

// A time step of step_s over 1.5 nominal intervals of interval_s is a gap.
// The tolerance absorbs clock jitter yet catches a single dropped sample (a
// step of 2 intervals).
constexpr bool is_gap(double step_s, double interval_s) { return step_s > 1.5 * interval_s; }

}  // namespace rinscal
