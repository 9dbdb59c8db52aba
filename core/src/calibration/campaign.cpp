#include "rinscal/calibration/campaign.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "rinscal/nav/imu.h"

namespace rinscal {
namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char text[200];
  std::snprintf(text, sizeof text, fmt, a, b, c);
  return text;
}

// The number of steps of step_c from from_c that stay at or below to_c, up to
// rounding (so that -40..70 by 10 has 11 plateaus, not 10 and a sliver).
long whole_steps(const CampaignSettings& s) {
  return std::lround(std::floor((s.to_c - s.from_c) / s.step_c + 1e-9));
}

}  // namespace

const char* approach_name(Approach a) {
  switch (a) {
    case Approach::Heating:
      return "heating";
    case Approach::Cooling:
      return "cooling";
    case Approach::Held:
      break;
  }
  return "held";
}

std::string campaign_problem(const CampaignSettings& s) {
  const struct {
    const char* name;
    double value;
  } temperatures[] = {{"from", s.from_c}, {"to", s.to_c}, {"ambient", s.ambient_c}};
  for (const auto& t : temperatures)
    if (!std::isfinite(t.value) || t.value < kMinTemperatureC || t.value > kMaxTemperatureC)
      return std::string(t.name) +
             format(" %g degC is beyond %g..%g degC", t.value, kMinTemperatureC, kMaxTemperatureC);
  if (!(s.step_c > 0.0) || !std::isfinite(s.step_c))
    return format("step %g degC: the step must be positive", s.step_c);
  if (s.from_c > s.to_c)
    return format(
        "from %g degC is above to %g degC: a campaign climbs from the one to the other (and may come back "
        "down)",
        s.from_c, s.to_c);
  if (!(s.chamber_rate_c_per_min > 0.0) || !std::isfinite(s.chamber_rate_c_per_min))
    return format("chamber rate %g degC/min: it must be positive", s.chamber_rate_c_per_min);
  if (!(s.time_constant_s > 0.0) || !std::isfinite(s.time_constant_s))
    return format("time constant %g s: it must be positive", s.time_constant_s);
  if (!(s.settle_c > 0.0)) return format("settle %g degC: it must be positive", s.settle_c);
  if (s.soak_s && (!(*s.soak_s >= 0.0) || !std::isfinite(*s.soak_s)))
    return format("soak %g s: it must not be negative", *s.soak_s);
  if (whole_steps(s) + 1 > kMaxCampaignPlateaus)
    return format("%g to %g degC by %g degC", s.from_c, s.to_c, s.step_c) + " is more than " +
           std::to_string(kMaxCampaignPlateaus) + " plateaus";
  return {};
}

std::vector<double> campaign_temperatures(const CampaignSettings& s) {
  std::vector<double> up;
  const long n = whole_steps(s);
  // Each from from_c, not by adding steps, so that rounding does not accumulate.
  for (long i = 0; i <= n; ++i) up.push_back(std::min(s.from_c + static_cast<double>(i) * s.step_c, s.to_c));
  if (s.to_c - up.back() > 1e-9 * s.step_c) up.push_back(s.to_c);
  std::vector<double> all = up;
  if (s.up_and_down)
    for (auto it = up.rbegin() + 1; it != up.rend(); ++it) all.push_back(*it);
  return all;
}

double lag_after_ramp_c(double delta_c, const CampaignSettings& s) {
  const double rate_c_s = s.chamber_rate_c_per_min / 60.0;
  const double rt = rate_c_s * s.time_constant_s;
  return rt * -std::expm1(-std::fabs(delta_c) / rt);
}

CampaignPlan plan_campaign(const CampaignSettings& settings, const RotationPath& path) {
  const std::string problem = campaign_problem(settings);
  if (!problem.empty()) throw std::invalid_argument(problem);
  CampaignPlan plan;
  plan.settings = settings;
  plan.path = path;
  const double tau = settings.time_constant_s;
  double previous_c = settings.ambient_c, now_s = 0.0;
  for (const double t : campaign_temperatures(settings)) {
    CampaignPlateau p;
    p.temperature_c = t;
    p.approach = t > previous_c ? Approach::Heating : t < previous_c ? Approach::Cooling : Approach::Held;
    p.transition_s = std::fabs(t - previous_c) / settings.chamber_rate_c_per_min * 60.0;
    const double lag = lag_after_ramp_c(t - previous_c, settings);
    p.soak_s = settings.soak_s ? *settings.soak_s
                               : (lag > settings.settle_c ? tau * std::log(lag / settings.settle_c) : 0.0);
    p.residual_c = lag * std::exp(-p.soak_s / tau);
    p.residual_rate_c_per_h = p.residual_c / tau * 3600.0;
    p.path_s = path.end_s;
    p.path_start_s = now_s + p.transition_s + p.soak_s;
    p.end_s = p.path_start_s + p.path_s;
    now_s = p.end_s;
    plan.transition_s += p.transition_s;
    plan.soak_s += p.soak_s;
    plan.path_s += p.path_s;
    plan.plateaus.push_back(p);
    previous_c = t;
  }
  plan.total_s = now_s;
  return plan;
}

}  // namespace rinscal
