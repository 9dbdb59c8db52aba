#pragma once
// A campaign's chamber plan as "rinscal-campaign/1" JSON (docs/formats.md):
// the settings, the soak rule, the path (a rinscal-path/1 object), each
// plateau's times and the totals, in degC and seconds.

#include <string>

#include "rinscal/calibration/campaign.h"

namespace rinscal {

std::string campaign_to_json(const CampaignPlan& plan);
// std::runtime_error naming the file when it cannot be written.
void save_campaign(const CampaignPlan& plan, const std::string& filename);

}  // namespace rinscal
