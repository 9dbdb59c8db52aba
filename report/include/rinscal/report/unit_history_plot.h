#pragma once
// One parameter of a unit over its sessions, in its user unit against the
// session date: each estimate with its 1-sigma bar (accepted blue, rejected
// grey, outliers red), and the accepted sessions' mean with the band of their
// standard deviation. For the window's unit history and its report page.

#include <qwt_plot.h>

#include "rinscal/calibration/unit_history.h"

namespace rinscal::report {

class UnitHistoryPlot : public QwtPlot {
 public:
  UnitHistoryPlot(const UnitHistory& history, int parameter, QWidget* parent = nullptr);
};

}  // namespace rinscal::report
