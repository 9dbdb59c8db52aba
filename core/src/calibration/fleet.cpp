#include "rinscal/calibration/fleet.h"

#include "rinscal/calibration/unit_history.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rinscal {

std::vector<int> FleetSummary::outlier_units() const {
  std::vector<int> out;
  for (const FleetParameter& p : parameters) out.insert(out.end(), p.outliers.begin(), p.outliers.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

FleetSummary fleet_summary(std::vector<FleetUnit> units) {
  for (const FleetUnit& u : units)
    if (!u.estimate.sigma) throw std::invalid_argument("fleet: unit " + u.serial + " has no sigma");
  FleetSummary f;
  f.units = std::move(units);
  if (f.units.empty()) return f;
  const std::size_t n = f.units.size();
  std::vector<CalibVector> value(n), sigma(n);
  for (std::size_t i = 0; i < n; ++i) {
    value[i] = f.units[i].estimate.value.to_vector();
    sigma[i] = f.units[i].estimate.sigma->to_vector();
  }
  for (int p = 0; p < kNumCalibParams; ++p) {
    FleetParameter& r = f.parameters[p];
    std::vector<double> x(n), s(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = value[i][p], s[i] = sigma[i][p];
    const RobustSpread robust = robust_spread(x);
    r.median = robust.median;
    r.spread = robust.sd;
    r.typical_sigma = median(s);
    r.scale = std::max(r.spread, r.typical_sigma);
    r.z.resize(n);
    for (std::size_t i = 0; i < n; ++i) r.z[i] = r.scale > 0.0 ? (x[i] - r.median) / r.scale : 0.0;
    if (static_cast<int>(n) < kFleetMinUnits) continue;
    for (int i = 0; i < static_cast<int>(n); ++i)
      if (std::abs(r.z[i]) > kFleetZ) r.outliers.push_back(i);
    std::stable_sort(r.outliers.begin(), r.outliers.end(),
                     [&](int a, int b) { return std::abs(r.z[a]) > std::abs(r.z[b]); });
  }
  return f;
}

}  // namespace rinscal
