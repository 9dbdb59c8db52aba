#pragma once
// One parameter of a unit against temperature over its thermal campaign
// (db::ThermalCampaign): each accepted session's estimate at its mean
// temperature with its 1-sigma bar, heating and cooling sessions by their
// own symbol, and the fitted model with the band of its 1-sigma there
// (ThermalModel::sigma_at). For the window's "vs temperature" view and the
// thermal report.

#include <qwt_plot.h>

#include "rinscal/db/thermal_campaign.h"

namespace rinscal::report {

// The user unit of a thermal parameter (0..30): calib_param_units(), and
// microseconds for the accelerometer delay, as rinscal-thermal/1 writes it.
struct ThermalParamUnit {
  const char* unit;
  double si_per_unit;
};
ThermalParamUnit thermal_param_unit(int parameter);

class ThermalPlot : public QwtPlot {
 public:
  // Without a fit, or for a parameter the fit left out, the points alone.
  ThermalPlot(const db::ThermalCampaign& campaign, int parameter, QWidget* parent = nullptr);
};

}  // namespace rinscal::report
