// rinscal --batch --design-campaign --from C --to C --step C [--up-and-down]
// [--soak-s S] [--time-constant-s S] [--chamber-rate-c-per-min R] [--path FILE]
// [--save-campaign OUT.json]: the chamber plan of a temperature campaign
// (rinscal/calibration/campaign.h). The path is --path's, else the one
// --design-path would design (its options apply); the unit's noise does not
// follow the temperature in the error model, so one path serves every plateau.

#include <cstdio>

#include "batch.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/calibration/campaign.h"
#include "rinscal/io/document/campaign_file.h"

namespace rinscal::app {
namespace {

CampaignSettings campaign_settings(const Options& o) {
  for (const char* required : {"from", "to", "step"})
    if (!o.isSet(required)) throw Failure{kBadInput, "--design-campaign needs --from C --to C --step C"};
  CampaignSettings s;
  s.from_c = o.number("from");
  s.to_c = o.number("to");
  s.step_c = o.number("step");
  s.up_and_down = o.isSet("up-and-down");
  if (o.isSet("soak-s")) s.soak_s = o.number("soak-s", 0.0);
  if (o.isSet("time-constant-s")) s.time_constant_s = o.number("time-constant-s");
  if (o.isSet("chamber-rate-c-per-min")) s.chamber_rate_c_per_min = o.number("chamber-rate-c-per-min");
  const std::string problem = campaign_problem(s);
  if (!problem.empty()) throw Failure{kBadInput, "--design-campaign: " + problem};
  return s;
}

void print_campaign(const CampaignPlan& plan) {
  const CampaignSettings& s = plan.settings;
  std::printf("campaign: %zu plateaus, %g to %g degC by %g degC%s, from %g degC ambient at %g degC/min\n",
              plan.plateaus.size(), s.from_c, s.to_c, s.step_c, s.up_and_down ? " and back down" : "",
              s.ambient_c, s.chamber_rate_c_per_min);
  if (s.soak_s)
    std::printf("soak: %.0f s at every plateau (given)\n", *s.soak_s);
  else
    std::printf("soak: until the unit is within %g degC of the air, by its thermal time constant of %.0f s\n",
                s.settle_c, s.time_constant_s);
  std::printf("path: %s, %.0f s at every plateau\n\n", plan.path.name.c_str(), plan.path.end_s);
  std::printf("%4s %8s %9s %9s %9s %9s %9s %10s %11s\n", "n", "temp_c", "approach", "ramp_min", "soak_min",
              "start_h", "path_s", "lag_c", "lag_c_per_h");
  int n = 0;
  for (const CampaignPlateau& p : plan.plateaus)
    std::printf("%4d %8g %9s %9.1f %9.1f %9.2f %9.0f %10.3f %11.3f\n", ++n, p.temperature_c,
                approach_name(p.approach), p.transition_s / 60.0, p.soak_s / 60.0, p.path_start_s / 3600.0,
                p.path_s, p.residual_c, p.residual_rate_c_per_h);
  std::printf("\nchamber time %.2f h: ramps %.2f h, soaks %.2f h, paths %.2f h\n", plan.total_s / 3600.0,
              plan.transition_s / 3600.0, plan.soak_s / 3600.0, plan.path_s / 3600.0);
}

}  // namespace

int runDesignCampaign(const Options& o) {
  const CampaignSettings settings = campaign_settings(o);  // bad input fails before a design
  const bool verbose = !o.isSet("quiet");
  RotationPath path;
  bool meets_limits = true;
  double worst_ratio = 0.0;
  if (o.isSet("path")) {
    path = load_path(o.text("path"));
    for (const PathProblem& p : validate(path, default_gimbal_limits()))
      throw Failure{kBadInput, "rotation path: " + p.message};
  } else {
    const PathDesignRun run = design_path_for(o);
    if (verbose) print_noise(run.noise);
    path = run.design.path;
    meets_limits = run.design.meets_limits;
    worst_ratio = run.design.worst_ratio;
  }
  const CampaignPlan plan = plan_campaign(settings, path);
  if (o.isSet("save-campaign")) save_campaign(plan, o.text("save-campaign"));
  if (verbose) {
    print_campaign(plan);
    if (o.isSet("save-campaign")) std::printf("wrote %s\n", o.text("save-campaign").c_str());
  }
  if (!meets_limits) {
    std::fprintf(stderr,
                 "rinscal: the designed path of %.0f s does not meet the limits (worst sigma/limit %.3f)\n",
                 path.end_s, worst_ratio);
    return kRejected;
  }
  return kAccepted;
}

}  // namespace rinscal::app
