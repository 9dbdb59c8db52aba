#pragma once
// The Allan deviation of one triad (gyros in deg/h, or accelerometers in ug)
// on log-log axes: each axis's curve with its 1-sigma confidence bars (the
// relative error of each point, IEEE 952 Annex C) and, dashed, the curve of
// its fitted noise terms. For the report's noise page and the window's view.

#include <qwt_plot.h>

#include "rinscal/calibration/noise_identification.h"

namespace rinscal::report {

class AllanPlot : public QwtPlot {
 public:
  // triad 0: gyros, 1: accelerometers.
  AllanPlot(const NoiseIdentification& id, int triad, QWidget* parent = nullptr);
};

}  // namespace rinscal::report
