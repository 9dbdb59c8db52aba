#pragma once
// A production lot at a glance: each parameter's distribution over the units
// of an archive, and the units that stand out. A unit is its latest accepted
// calibration (what it ships with); across units, the median and a robust
// spread, and the modified z-score of Iglewicz and Hoaglin, which names a
// unit more than kFleetZ robust standard deviations from the median.

#include <array>
#include <string>
#include <vector>

#include "rinscal/io/document/params_json.h"

namespace rinscal {

struct FleetUnit {
  std::string serial;
  ParameterSet estimate;  // with sigma
};

// One parameter over the units (SI).
struct FleetParameter {
  double median = 0.0;
  // 1.4826 x the median absolute deviation: the standard deviation of a
  // normal lot, unmoved by a few units far away.
  double spread = 0.0;
  // The median of the units' 1-sigma: how far apart identical units land by
  // the calibration's own noise.
  double typical_sigma = 0.0;
  // What a unit's distance from the median is counted in: the spread, never
  // less than the typical sigma, so a lot of identical units, whose spread is
  // only the calibrations' noise or (copied sessions) zero, names none.
  double scale = 0.0;
  // (value - median) / scale per unit, in FleetSummary::units' order; 0
  // where the scale is 0.
  std::vector<double> z;
  // Indices into FleetSummary::units with |z| > kFleetZ, the largest |z|
  // first; needs kFleetMinUnits units.
  std::vector<int> outliers;
};

// Iglewicz and Hoaglin's limit on the modified z-score 0.6745 (x - median) /
// MAD, which is (x - median) / spread.
inline constexpr double kFleetZ = 3.5;
// Below this many units a median absolute deviation says nothing: no unit
// stands out.
inline constexpr int kFleetMinUnits = 3;

struct FleetSummary {
  std::vector<FleetUnit> units;  // as given
  std::array<FleetParameter, kNumCalibParams> parameters;
  // The units that stand out in any parameter, indices into units, ascending.
  std::vector<int> outlier_units() const;
};

// Every unit's estimate must carry a sigma (std::invalid_argument otherwise).
FleetSummary fleet_summary(std::vector<FleetUnit> units);

}  // namespace rinscal
