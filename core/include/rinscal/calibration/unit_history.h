#pragma once
// A unit's calibrations over months: each parameter's estimate and 1-sigma
// per session, and its repeatability, the scatter of the accepted sessions'
// estimates against the sigma they claimed. A ratio near 1 says the sigmas
// are honest and the unit stable; well above 1, the unit drifts between
// sessions or the filter is optimistic. And each parameter's control chart
// over the accepted sessions: has the unit changed?

#include <array>
#include <string>
#include <vector>

#include "rinscal/calibration/control_chart.h"
#include "rinscal/io/document/params_json.h"

namespace rinscal {

struct UnitSession {
  std::string label;      // how tables name it, e.g. "12"
  double time_s = 0.0;    // its start, seconds since 1970 (UTC)
  ParameterSet estimate;  // with sigma; a session without is shown, not counted
  bool accepted = false;
};

// Over the accepted sessions with a sigma, outliers left out (SI).
struct Repeatability {
  int sessions = 0;
  double mean = 0.0;
  double sd = 0.0;          // sample standard deviation (n - 1); 0 below 2 sessions
  double mean_sigma = 0.0;  // RMS of the sessions' 1-sigma
  double ratio = 0.0;       // sd / mean_sigma; 0 when either is
  // Indices into UnitHistory::sessions of the accepted sessions whose
  // estimate lies more than kOutlierZ robust standard deviations from the
  // median (the spread: 1.4826 x the median absolute deviation, never less
  // than the session's own sigma); needs 3 accepted sessions.
  std::vector<int> outliers;
};

inline constexpr double kOutlierZ = 5.0;

struct UnitHistory {
  std::vector<UnitSession> sessions;  // oldest first
  std::array<Repeatability, kNumCalibParams> parameters;
  // Indices into sessions of the accepted sessions with a sigma, oldest
  // first: point j of every chart is session charted[j]. Outliers stay in:
  // a chart is there to flag them.
  std::vector<int> charted;
  std::array<ControlChart, kNumCalibParams> charts;
};

UnitHistory unit_history(std::vector<UnitSession> sessions);

// The median of values (not empty): the mean of the middle two of an even count.
double median(std::vector<double> values);

// The median of values (not empty) and their robust standard deviation,
// 1.4826 times the median absolute deviation (a normal sample's sd).
struct RobustSpread {
  double median = 0.0, sd = 0.0;
};
RobustSpread robust_spread(std::vector<double> values);

}  // namespace rinscal
