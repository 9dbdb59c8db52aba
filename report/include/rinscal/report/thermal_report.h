#pragma once
// The thermal report of a unit: in the acceptance report's layout, the
// campaign (its sessions with their temperatures and directions), the
// outliers and the hysteresis, the model's coefficients (p(T_ref), c1, c2
// with their sigma and the order) per parameter, then the gyro and
// accelerometer biases and scale factors against temperature (ThermalPlot).
// Needs a QApplication, never a display.

#include <QDateTime>
#include <QString>

#include "rinscal/db/thermal_campaign.h"

namespace rinscal::report {

struct ThermalReportData {
  QString unitSerial, archiveName, softwareVersion;
  QDateTime createdUtc;
  const db::ThermalCampaign* campaign = nullptr;
};

// An empty string on success, else a message naming the file (and, for a
// campaign without a model, why it has none).
QString writeThermalPdf(const ThermalReportData& data, const QString& filename);

// The gyro and accelerometer biases and scale factors (x, y, z each), in the
// order the report plots them.
const std::array<int, 12>& thermal_main_parameters();

}  // namespace rinscal::report
