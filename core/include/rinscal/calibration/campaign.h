#pragma once
// A temperature campaign's chamber plan (rinscal --batch
// --design-campaign, docs/formats.md "rinscal-campaign/1"): the plateaus in
// the order the chamber visits them, the soak at each, the calibration path
// run there, and the chamber time.
//
// The soak. The unit is taken to lag the chamber air as a first-order system
// of time constant tau (its housing on the chamber's plate), and to start
// soaked at the ambient temperature. While the air ramps by |dT| at rate r the
// unit falls behind by e = r tau (1 - exp(-|dT| / (r tau))); holding the
// plateau, that lag decays as exp(-t / tau), so the soak that leaves settle_c
// is tau ln(e / settle_c). The unit then still drifts at settle_c / tau (0.3
// degC/h at the defaults), the dT/dt the gyro bias follows (thermal.h).

#include <optional>
#include <string>
#include <vector>

#include "rinscal/gimbal/path.h"

namespace rinscal {

struct CampaignSettings {
  double from_c = -40.0, to_c = 70.0, step_c = 10.0;  // from_c <= to_c, step_c > 0
  // After to_c, back down to from_c through the same plateaus: each but the
  // top is calibrated heating and cooling, which shows the hysteresis.
  bool up_and_down = false;
  // The same soak at every plateau; empty: from the time constant (above).
  std::optional<double> soak_s;
  // 20 min: a stated assumption for a navigation-grade IMU of a few kg;
  // a unit's own shows in a warm-up log (the temperature's exponential).
  double time_constant_s = 1200.0;
  double settle_c = 0.1;  // the lag the soak leaves
  double ambient_c = 20.0;
  double chamber_rate_c_per_min = 1.0;
};

// The campaign's plateaus at most, beyond which a step is a typing error.
inline constexpr int kMaxCampaignPlateaus = 200;

// What is wrong with the settings (the first problem), empty when nothing:
// temperatures beyond kMin/kMaxTemperatureC (imu.h), from above to, a step,
// rate or time constant not positive, a negative soak, too many plateaus.
std::string campaign_problem(const CampaignSettings& settings);

// The plateau temperatures in the chamber's order: from_c, from_c + step_c,
// ... and to_c itself (the last step shorter where the span is not a
// multiple of the step); up_and_down adds the way back without to_c again.
std::vector<double> campaign_temperatures(const CampaignSettings& settings);

enum class Approach { Heating, Cooling, Held };  // how the chamber reached a plateau
const char* approach_name(Approach a);           // "heating", "cooling", "held"

// The lag behind the air after a ramp of delta_c at the settings' rate and time constant.
double lag_after_ramp_c(double delta_c, const CampaignSettings& settings);

struct CampaignPlateau {
  double temperature_c = 0.0;
  Approach approach = Approach::Held;  // from the previous plateau (the ambient for the first)
  double transition_s = 0.0;           // the ramp: |dT| at the chamber rate
  double soak_s = 0.0;
  double path_start_s = 0.0;           // chamber time when the calibration path starts
  double path_s = 0.0;                 // the path's end_s
  double end_s = 0.0;                  // chamber time when it ends
  double residual_c = 0.0;             // the unit's lag behind the air when the path starts
  double residual_rate_c_per_h = 0.0;  // and its rate of change then
};

struct CampaignPlan {
  CampaignSettings settings;
  RotationPath path;  // run at every plateau
  std::vector<CampaignPlateau> plateaus;
  double transition_s = 0.0, soak_s = 0.0, path_s = 0.0;  // the sums
  double total_s = 0.0;                                   // from the first ramp to the end of the last path
};

// std::invalid_argument with campaign_problem's message for bad settings.
CampaignPlan plan_campaign(const CampaignSettings& settings, const RotationPath& path);

}  // namespace rinscal
