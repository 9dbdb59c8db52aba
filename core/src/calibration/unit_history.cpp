#include "rinscal/calibration/unit_history.h"

#include <algorithm>
#include <cmath>

namespace rinscal {

double median(std::vector<double> v) {
  const std::size_t n = v.size();
  std::nth_element(v.begin(), v.begin() + n / 2, v.end());
  const double upper = v[n / 2];
  if (n % 2) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + n / 2));
}

RobustSpread robust_spread(std::vector<double> values) {
  RobustSpread r;
  r.median = median(values);
  for (double& x : values) x = std::abs(x - r.median);
  r.sd = 1.4826 * median(std::move(values));
  return r;
}

UnitHistory unit_history(std::vector<UnitSession> sessions) {
  UnitHistory h;
  std::stable_sort(sessions.begin(), sessions.end(),
                   [](const UnitSession& a, const UnitSession& b) { return a.time_s < b.time_s; });
  h.sessions = std::move(sessions);
  for (int i = 0; i < static_cast<int>(h.sessions.size()); ++i)
    if (h.sessions[i].accepted && h.sessions[i].estimate.sigma) h.charted.push_back(i);
  for (int p = 0; p < kNumCalibParams; ++p) {
    Repeatability& r = h.parameters[p];
    const auto value = [&](int i) { return h.sessions[i].estimate.value.to_vector()[p]; };
    const auto sigma = [&](int i) { return h.sessions[i].estimate.sigma->to_vector()[p]; };
    std::vector<double> series, stated;
    for (int i : h.charted) {
      series.push_back(value(i));
      stated.push_back(sigma(i));
    }
    h.charts[p] = control_chart(std::move(series), stated);
    std::vector<int> kept = h.charted;
    if (h.charted.size() >= 3) {
      std::vector<double> x;
      for (int i : h.charted) x.push_back(value(i));
      const RobustSpread robust = robust_spread(std::move(x));
      kept.clear();
      for (int i : h.charted) {
        if (std::abs(value(i) - robust.median) > kOutlierZ * std::max(robust.sd, sigma(i)))
          r.outliers.push_back(i);
        else
          kept.push_back(i);
      }
    }
    r.sessions = static_cast<int>(kept.size());
    if (kept.empty()) continue;
    double sum = 0.0, sigma2 = 0.0;
    for (int i : kept) {
      sum += value(i);
      sigma2 += sigma(i) * sigma(i);
    }
    r.mean = sum / r.sessions;
    r.mean_sigma = std::sqrt(sigma2 / r.sessions);
    if (r.sessions >= 2) {
      double ss = 0.0;
      for (int i : kept) ss += (value(i) - r.mean) * (value(i) - r.mean);
      r.sd = std::sqrt(ss / (r.sessions - 1));
    }
    r.ratio = r.sd > 0.0 && r.mean_sigma > 0.0 ? r.sd / r.mean_sigma : 0.0;
  }
  return h;
}

}  // namespace rinscal
