#pragma once
// A unit's thermal campaign as archived: its accepted sessions that have a
// temperature and a sigma, as the thermal fit takes them, and the fit over
// them (fit_thermal, docs/filter.md "Thermal model"). For the window's
// "vs temperature" view and the thermal report.

#include <QList>
#include <QString>
#include <optional>
#include <vector>

#include "rinscal/calibration/thermal_fit.h"
#include "rinscal/db/archive.h"

namespace rinscal::db {

struct ThermalCampaign {
  // inputs[i] is sessions[i], oldest first; ThermalSessionInput::id is the
  // session id.
  QList<SessionRecord> sessions;
  std::vector<ThermalSessionInput> inputs;
  // Accepted sessions left out: their log had no temperature, or their
  // estimate no sigma.
  int withoutTemperature = 0, withoutSigma = 0;
  // Of the inputs' mean temperatures, as fit_thermal counts them (closer
  // than kThermalPlateauC is one): a model needs two.
  int plateaus = 0;
  // Nothing, and why (ThermalFitError's message: one plateau, one session),
  // when the sessions cannot give a model.
  std::optional<ThermalFit> fit;
  QString whyNoFit;
};

// Nothing, and why, when the archive cannot be read (as loadUnitHistory).
std::optional<ThermalCampaign> loadThermalCampaign(const Archive& archive, const QString& unitSerial,
                                                   const ThermalFitOptions& options, QString* why);

}  // namespace rinscal::db
