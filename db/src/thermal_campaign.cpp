#include "rinscal/db/thermal_campaign.h"
#include "rinscal/db/unit_history.h"

namespace rinscal::db {

std::optional<ThermalCampaign> loadThermalCampaign(const Archive& archive, const QString& unitSerial,
                                                   const ThermalFitOptions& options, QString* why) {
  const std::optional<QList<AcceptedSession>> accepted =
      acceptedSessionsWithTemperature(archive, unitSerial, why);
  if (!accepted) return std::nullopt;
  ThermalCampaign c;
  for (const AcceptedSession& a : *accepted) {
    if (!a.session.temperature.known()) {
      ++c.withoutTemperature;
      continue;
    }
    if (!a.estimate.sigma) {
      ++c.withoutSigma;
      continue;
    }
    c.sessions.append(a.session);
    c.inputs.push_back(
        {std::to_string(a.session.id), a.session.temperature, a.estimate.value, *a.estimate.sigma});
  }
  c.plateaus = thermal_plateaus(c.inputs);
  try {
    c.fit = fit_thermal(c.inputs, options);
  } catch (const ThermalFitError& e) {
    c.whyNoFit = QString::fromUtf8(e.what());
  }
  return c;
}

}  // namespace rinscal::db
