#include "rinscal/calibration/control_chart.h"

#include <algorithm>
#include <cmath>

namespace rinscal {
namespace {

// Whether, of the n points ending at i, at least k lie beyond zones sigmas
// on the side of point i, point i among them.
bool beyondOnItsSide(const ControlChart& c, int i, int n, int k, double zones) {
  if (i + 1 < n) return false;
  const double side = c.values[i] >= c.center ? 1.0 : -1.0;
  const auto beyond = [&](int j) { return side * (c.values[j] - c.center) > zones * c.sigma; };
  if (!beyond(i)) return false;
  int count = 0;
  for (int j = i - n + 1; j <= i; ++j) count += beyond(j);
  return count >= k;
}

bool eightOnOneSide(const ControlChart& c, int i) {
  if (i + 1 < 8) return false;
  int above = 0, below = 0;
  for (int j = i - 7; j <= i; ++j) {
    above += c.values[j] > c.center;
    below += c.values[j] < c.center;
  }
  return above == 8 || below == 8;
}

// Six points, five steps each the same way.
bool sixTrending(const ControlChart& c, int i) {
  if (i + 1 < 6) return false;
  int up = 0, down = 0;
  for (int j = i - 4; j <= i; ++j) {
    up += c.values[j] > c.values[j - 1];
    down += c.values[j] < c.values[j - 1];
  }
  return up == 5 || down == 5;
}

// The EWMA and its limits (Montgomery §9.2), which widen from the first
// point to their asymptote.
void ewma(ControlChart& c) {
  double z = c.center, shrink = 1.0;
  for (double x : c.values) {
    z = kEwmaLambda * x + (1.0 - kEwmaLambda) * z;
    shrink *= (1.0 - kEwmaLambda) * (1.0 - kEwmaLambda);
    const double half = kEwmaL * c.sigma * std::sqrt(kEwmaLambda / (2.0 - kEwmaLambda) * (1.0 - shrink));
    c.ewma.push_back(z);
    c.ewma_ucl.push_back(c.center + half);
    c.ewma_lcl.push_back(c.center - half);
  }
}

void judge(ControlChart& c) {
  c.ucl = c.center + 3.0 * c.sigma;
  c.lcl = c.center - 3.0 * c.sigma;
  ewma(c);
  for (int i = 0; i < static_cast<int>(c.values.size()); ++i) {
    const bool broken[kNumControlRules] = {beyondOnItsSide(c, i, 1, 1, 3.0),
                                           beyondOnItsSide(c, i, 3, 2, 2.0),
                                           beyondOnItsSide(c, i, 5, 4, 1.0),
                                           eightOnOneSide(c, i),
                                           sixTrending(c, i),
                                           c.ewma[i] > c.ewma_ucl[i] || c.ewma[i] < c.ewma_lcl[i]};
    for (int r = 0; r < kNumControlRules; ++r)
      if (broken[r]) c.violations.push_back({i, static_cast<ControlRule>(r)});
  }
}

}  // namespace

const char* control_rule_id(ControlRule rule) {
  switch (rule) {
    case ControlRule::Beyond3Sigma:
      return "beyond-3-sigma";
    case ControlRule::TwoOfThreeBeyond2Sigma:
      return "2-of-3-beyond-2-sigma";
    case ControlRule::FourOfFiveBeyond1Sigma:
      return "4-of-5-beyond-1-sigma";
    case ControlRule::EightOnOneSide:
      return "8-on-one-side";
    case ControlRule::SixTrending:
      return "6-trending";
    case ControlRule::EwmaBeyondLimit:
      return "ewma-beyond-limit";
  }
  return "";
}

const char* control_rule_text(ControlRule rule) {
  switch (rule) {
    case ControlRule::Beyond3Sigma:
      return "1 beyond 3 sigma";
    case ControlRule::TwoOfThreeBeyond2Sigma:
      return "2 of 3 beyond 2 sigma (same side)";
    case ControlRule::FourOfFiveBeyond1Sigma:
      return "4 of 5 beyond 1 sigma (same side)";
    case ControlRule::EightOnOneSide:
      return "8 in a row on one side";
    case ControlRule::SixTrending:
      return "6 in a row trending";
    case ControlRule::EwmaBeyondLimit:
      return "EWMA beyond its limit";
  }
  return "";
}

ControlChart control_chart(std::vector<double> values, const std::vector<double>& sigmas) {
  ControlChart c;
  c.values = std::move(values);
  if (static_cast<int>(c.values.size()) < kControlBaseline) return c;
  double sum = 0.0, range = 0.0, stated = 0.0;
  for (int i = 0; i < kControlBaseline; ++i) {
    sum += c.values[i];
    stated += sigmas[i] * sigmas[i];
    if (i > 0) range += std::abs(c.values[i] - c.values[i - 1]);
  }
  c.moving_range_sigma = range / (kControlBaseline - 1) / kMovingRangeD2;
  c.stated_sigma = std::sqrt(stated / kControlBaseline);
  const double sigma = std::max(c.moving_range_sigma, c.stated_sigma);
  if (!(sigma > 0.0)) return c;  // limits of zero width would flag any change at all
  c.baseline = kControlBaseline;
  c.center = sum / kControlBaseline;
  c.sigma = sigma;
  judge(c);
  return c;
}

ControlChart control_chart(std::vector<double> values, double center, double sigma) {
  ControlChart c;
  c.values = std::move(values);
  c.baseline = static_cast<int>(c.values.size());
  c.center = center;
  c.sigma = sigma;
  judge(c);
  return c;
}

}  // namespace rinscal
