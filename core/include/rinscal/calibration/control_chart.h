#pragma once
// A control chart over one parameter's estimates, session after session: has
// the unit changed? The Shewhart individuals chart with the Western Electric
// and Nelson run rules, and an EWMA chart for the small sustained shifts the
// individuals chart is slow to see (Montgomery, Introduction to Statistical
// Quality Control, 7th ed., §6.4 and §9.2).
//
// The limits come from a phase-I baseline, the first kControlBaseline
// points, and stay fixed after: limits from all the sessions would take a
// step in as spread and widen themselves around it. Before the baseline is
// complete there are no limits and no violation. Every point, the baseline's
// too, is judged against them.

#include <vector>

namespace rinscal {

inline constexpr int kControlBaseline = 8;  // points before limits exist
// The chart's sigma is the larger of the baseline's moving range's mean over
// d2, the expected range of two normal draws in sigma (Montgomery Table VI),
// and the RMS of the baseline sessions' own 1-sigma. 7 moving ranges know
// the scatter only to 34 % (1 sd) and give some units limits far too narrow;
// the calibration's sigma is honest (docs/accuracy.md, Repeatability) and
// known far better, so it is the floor. A unit that scatters more than its
// sigma says still gets the wider moving-range limits.
inline constexpr double kMovingRangeD2 = 1.128;
// EWMA z_i = lambda x_i + (1 - lambda) z_(i-1), z_0 the centre, limits
// centre +- L sigma sqrt(lambda / (2 - lambda) (1 - (1 - lambda)^(2 i)));
// lambda 0.2 with L 3, a pair of Montgomery's §9.2 (docs/control-charts.md
// states the false alarms they give here).
inline constexpr double kEwmaLambda = 0.2;
inline constexpr double kEwmaL = 3.0;

// Each is flagged at the point that completes it, that point part of the
// pattern; a pattern that goes on is flagged again at each further point.
enum class ControlRule {
  Beyond3Sigma,            // 1 point beyond 3 sigma
  TwoOfThreeBeyond2Sigma,  // 2 of 3 in a row beyond 2 sigma, same side
  FourOfFiveBeyond1Sigma,  // 4 of 5 in a row beyond 1 sigma, same side
  EightOnOneSide,          // 8 in a row on one side of the centre
  SixTrending,             // 6 in a row each above (below) the one before
  EwmaBeyondLimit,         // the EWMA beyond its limit
};
inline constexpr int kNumControlRules = 6;

// The rule's name in rinscal-unit-history/1, e.g. "2-of-3-beyond-2-sigma".
const char* control_rule_id(ControlRule rule);
// Its English text, e.g. "2 of 3 beyond 2 sigma (same side)".
const char* control_rule_text(ControlRule rule);

struct ControlViolation {
  int point = 0;  // index into ControlChart::values
  ControlRule rule = ControlRule::Beyond3Sigma;
};

struct ControlChart {
  std::vector<double> values;
  // Points that set the limits: kControlBaseline, or 0 without limits (a
  // shorter series, or a baseline with neither scatter nor a sigma).
  int baseline = 0;
  double center = 0.0, sigma = 0.0, ucl = 0.0, lcl = 0.0;  // the values' unit
  // What sigma is the larger of, where there are limits.
  double moving_range_sigma = 0.0, stated_sigma = 0.0;
  // One per value where there are limits, else empty.
  std::vector<double> ewma, ewma_ucl, ewma_lcl;
  std::vector<ControlViolation> violations;  // by point, then rule
  bool has_limits() const { return baseline > 0; }
};

// Limits from the first kControlBaseline values: the centre their mean, sigma
// the larger of their moving range's mean over kMovingRangeD2 and the RMS of
// their sigmas. sigmas[i] is value i's own 1-sigma, one per value.
ControlChart control_chart(std::vector<double> values, const std::vector<double>& sigmas);
// The rules on a known centre and sigma (baseline then counts every point):
// the rules' design, what their textbook false-alarm rates are for.
ControlChart control_chart(std::vector<double> values, double center, double sigma);

}  // namespace rinscal
