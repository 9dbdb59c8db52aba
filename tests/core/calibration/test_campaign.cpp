#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "rinscal/calibration/campaign.h"
#include "rinscal/io/document/campaign_file.h"

using namespace rinscal;

namespace {

// A 370 s path: the plan takes its length, not its steps.
RotationPath path370() {
  RotationPath p;
  p.name = "designed";
  p.end_s = 370.0;
  return p;
}

CampaignSettings zero_to_twenty() {
  CampaignSettings s;
  s.from_c = 0.0;
  s.to_c = 20.0;
  s.step_c = 10.0;
  return s;  // ambient 20 degC, 1 degC/min, tau 1200 s, settle 0.1 degC
}

}  // namespace

TEST(Campaign, PlateausGoUpAndBackDown) {
  CampaignSettings s;  // -40..70 by 10
  EXPECT_EQ(campaign_temperatures(s).size(), 12u);
  s.up_and_down = true;
  const std::vector<double> t = campaign_temperatures(s);
  ASSERT_EQ(t.size(), 23u);  // every plateau twice but the top
  EXPECT_EQ(t.front(), -40.0);
  EXPECT_EQ(t[11], 70.0);
  EXPECT_EQ(t[12], 60.0);
  EXPECT_EQ(t.back(), -40.0);
  s = zero_to_twenty();
  s.to_c = 25.0;  // not a multiple of the step: 25 itself ends it
  EXPECT_EQ(campaign_temperatures(s), (std::vector<double>{0.0, 10.0, 20.0, 25.0}));
  s.from_c = s.to_c = 5.0;
  EXPECT_EQ(campaign_temperatures(s), std::vector<double>{5.0});
  // Steps that do not add up in binary still reach the end without a sliver.
  s.from_c = 0.0;
  s.to_c = 0.3;
  s.step_c = 0.1;
  EXPECT_EQ(campaign_temperatures(s).size(), 4u);
}

// The totals against hand arithmetic: 20 -> 0 -> 10 -> 20 degC at 1 degC/min
// ramps 1200 + 600 + 600 s; with a given soak of 1 h at each, and 370 s paths,
// 2400 + 3 x 3600 + 3 x 370 = 14310 s.
TEST(Campaign, TotalsWithAGivenSoak) {
  CampaignSettings s = zero_to_twenty();
  s.soak_s = 3600.0;
  const CampaignPlan plan = plan_campaign(s, path370());
  ASSERT_EQ(plan.plateaus.size(), 3u);
  EXPECT_EQ(plan.plateaus[0].approach, Approach::Cooling);
  EXPECT_EQ(plan.plateaus[1].approach, Approach::Heating);
  EXPECT_DOUBLE_EQ(plan.plateaus[0].transition_s, 1200.0);
  EXPECT_DOUBLE_EQ(plan.plateaus[1].transition_s, 600.0);
  EXPECT_DOUBLE_EQ(plan.plateaus[0].path_start_s, 1200.0 + 3600.0);
  EXPECT_DOUBLE_EQ(plan.plateaus[1].path_start_s, 4800.0 + 370.0 + 600.0 + 3600.0);
  EXPECT_DOUBLE_EQ(plan.transition_s, 2400.0);
  EXPECT_DOUBLE_EQ(plan.soak_s, 10800.0);
  EXPECT_DOUBLE_EQ(plan.path_s, 1110.0);
  EXPECT_DOUBLE_EQ(plan.total_s, 14310.0);
  EXPECT_DOUBLE_EQ(plan.plateaus.back().end_s, plan.total_s);
  // The lag left by 1 h = 3 tau: 20 (1 - e^-1) degC after the 20 degC ramp (r tau = 20 degC), times e^-3.
  EXPECT_NEAR(plan.plateaus[0].residual_c, 20.0 * (1.0 - std::exp(-1.0)) * std::exp(-3.0), 1e-12);
  EXPECT_NEAR(plan.plateaus[0].residual_rate_c_per_h, plan.plateaus[0].residual_c * 3.0, 1e-12);
}

// The soak from the time constant: r tau = 20 degC; a 20 degC ramp leaves
// 20 (1 - e^-1) = 12.6424 degC, a 10 degC ramp 20 (1 - e^-0.5) = 7.8694 degC;
// down to 0.1 degC takes 1200 ln(126.424) = 5807.57 s and 1200 ln(78.694) = 5238.68 s.
TEST(Campaign, SoakFromTheTimeConstant) {
  const CampaignPlan plan = plan_campaign(zero_to_twenty(), path370());
  ASSERT_EQ(plan.plateaus.size(), 3u);
  EXPECT_NEAR(lag_after_ramp_c(-20.0, plan.settings), 12.642411, 1e-6);
  EXPECT_NEAR(plan.plateaus[0].soak_s, 5807.5707, 1e-3);
  EXPECT_NEAR(plan.plateaus[1].soak_s, 5238.6783, 1e-3);
  EXPECT_NEAR(plan.plateaus[2].soak_s, 5238.6783, 1e-3);
  for (const CampaignPlateau& p : plan.plateaus) {
    EXPECT_NEAR(p.residual_c, 0.1, 1e-12);
    EXPECT_NEAR(p.residual_rate_c_per_h, 0.3, 1e-12);  // 0.1 degC / 1200 s
  }
  EXPECT_NEAR(plan.total_s, 2400.0 + 5807.5707 + 2.0 * 5238.6783 + 1110.0, 3e-3);
  // A plateau at the ambient needs neither ramp nor soak.
  CampaignSettings s = zero_to_twenty();
  s.from_c = 20.0;
  s.to_c = 20.0;
  const CampaignPlan held = plan_campaign(s, path370());
  ASSERT_EQ(held.plateaus.size(), 1u);
  EXPECT_EQ(held.plateaus[0].approach, Approach::Held);
  EXPECT_EQ(held.total_s, 370.0);
}

TEST(Campaign, BadSettingsSayWhy) {
  const auto problem = [](auto change) {
    CampaignSettings s = zero_to_twenty();
    change(s);
    return campaign_problem(s);
  };
  EXPECT_EQ(campaign_problem(zero_to_twenty()), "");
  EXPECT_EQ(problem([](CampaignSettings& s) { s.from_c = 30.0; }),
            "from 30 degC is above to 20 degC: a campaign climbs from the one to the other (and may come "
            "back down)");
  EXPECT_EQ(problem([](CampaignSettings& s) { s.step_c = 0.0; }), "step 0 degC: the step must be positive");
  EXPECT_EQ(problem([](CampaignSettings& s) { s.step_c = -5.0; }), "step -5 degC: the step must be positive");
  EXPECT_EQ(problem([](CampaignSettings& s) { s.to_c = 250.0; }), "to 250 degC is beyond -100..200 degC");
  EXPECT_EQ(problem([](CampaignSettings& s) { s.from_c = -120.0; }),
            "from -120 degC is beyond -100..200 degC");
  EXPECT_EQ(problem([](CampaignSettings& s) { s.chamber_rate_c_per_min = 0.0; }),
            "chamber rate 0 degC/min: it must be positive");
  EXPECT_EQ(problem([](CampaignSettings& s) { s.soak_s = -1.0; }), "soak -1 s: it must not be negative");
  EXPECT_EQ(problem([](CampaignSettings& s) { s.step_c = 0.01; }),
            "0 to 20 degC by 0.01 degC is more than 200 plateaus");
  CampaignSettings bad = zero_to_twenty();
  bad.step_c = 0.0;
  EXPECT_THROW(plan_campaign(bad, path370()), std::invalid_argument);
}

TEST(Campaign, JsonHasThePlanAndThePath) {
  CampaignSettings s = zero_to_twenty();
  s.up_and_down = true;
  const CampaignPlan plan = plan_campaign(s, path370());
  const nlohmann::json j = nlohmann::json::parse(campaign_to_json(plan));
  EXPECT_EQ(j.at("format"), "rinscal-campaign/1");
  EXPECT_EQ(j.at("soak").at("rule"), "time-constant");
  EXPECT_EQ(j.at("path").at("format"), "rinscal-path/1");
  EXPECT_EQ(j.at("path").at("end_s"), 370.0);
  ASSERT_EQ(j.at("plateaus").size(), 5u);  // 0 10 20 10 0
  EXPECT_EQ(j.at("plateaus")[3].at("temperature_c"), 10.0);
  EXPECT_EQ(j.at("plateaus")[3].at("approach"), "cooling");
  EXPECT_EQ(j.at("totals").at("plateaus"), 5);
  EXPECT_EQ(j.at("totals").at("total_s").get<double>(), plan.total_s);
}
