#include "rinscal/io/document/campaign_file.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace rinscal {

std::string campaign_to_json(const CampaignPlan& plan) {
  using nlohmann::json;
  const CampaignSettings& s = plan.settings;
  json plateaus = json::array();
  for (const CampaignPlateau& p : plan.plateaus)
    plateaus.push_back({{"temperature_c", p.temperature_c},
                        {"approach", approach_name(p.approach)},
                        {"transition_s", p.transition_s},
                        {"soak_s", p.soak_s},
                        {"path_start_s", p.path_start_s},
                        {"path_s", p.path_s},
                        {"end_s", p.end_s},
                        {"residual_c", p.residual_c},
                        {"residual_rate_c_per_h", p.residual_rate_c_per_h}});
  const json j = {
      {"format", "rinscal-campaign/1"},
      {"from_c", s.from_c},
      {"to_c", s.to_c},
      {"step_c", s.step_c},
      {"up_and_down", s.up_and_down},
      {"ambient_c", s.ambient_c},
      {"chamber_rate_c_per_min", s.chamber_rate_c_per_min},
      {"soak",
       {{"rule", s.soak_s ? "given" : "time-constant"},
        {"time_constant_s", s.time_constant_s},
        {"settle_c", s.settle_c}}},
      {"path", json::parse(path_to_json(plan.path))},
      {"plateaus", plateaus},
      {"totals",
       {{"plateaus", plan.plateaus.size()},
        {"transition_s", plan.transition_s},
        {"soak_s", plan.soak_s},
        {"path_s", plan.path_s},
        {"total_s", plan.total_s}}},
  };
  return j.dump(2) + "\n";
}

void save_campaign(const CampaignPlan& plan, const std::string& filename) {
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  out << campaign_to_json(plan);
  out.flush();
  if (!out) throw std::runtime_error(filename + ": cannot write");
}

}  // namespace rinscal
