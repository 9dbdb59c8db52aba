#pragma once
// One parameter over a lot's units (core's fleet_summary), in its user unit:
// each unit's value with its 1-sigma bar, by serial along the axis, the
// median, and the band within which a unit does not stand out (the median
// +- kFleetZ x the scale); the units beyond it in red. Told in its tooltip,
// not a legend.

#include <qwt_plot.h>

#include <QStringList>

#include "rinscal/calibration/fleet.h"

namespace rinscal::report {

class FleetPlot : public QwtPlot {
 public:
  // serials[i] names fleet.units[i] along the axis.
  FleetPlot(const FleetSummary& fleet, const QStringList& serials, int parameter, QWidget* parent = nullptr);
};

}  // namespace rinscal::report
