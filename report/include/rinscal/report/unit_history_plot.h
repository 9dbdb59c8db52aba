#pragma once
// One parameter of a unit over its sessions, in its user unit against the
// session date: each estimate with its 1-sigma bar (accepted blue, rejected
// grey, outliers red) and its control chart (rinscal/calibration/
// control_chart.h): the centre and the 3-sigma limits from the first
// accepted sessions, where the baseline ends, and each point that broke a
// rule ringed, its tooltip naming the rules. Before the chart has limits,
// the accepted sessions' mean with the band of their standard deviation. For
// the window's unit history and its report page.

#include <qwt_plot.h>

#include <QString>
#include <QVector>

#include "rinscal/calibration/unit_history.h"

namespace rinscal::report {

// The rule's name in the language of the report, e.g. "1 beyond 3σ".
QString controlRuleName(ControlRule rule);

// The sessions the parameter's chart flagged, runs of consecutive charted
// sessions as ranges: "10–18, 21"; empty where none.
QString flaggedSessionsText(const UnitHistory& history, int parameter);

class UnitHistoryPlot : public QwtPlot {
 public:
  UnitHistoryPlot(const UnitHistory& history, int parameter, QWidget* parent = nullptr);

  // A point ringed for breaking a rule: where it is drawn (the plot's
  // coordinates) and what it says, "Session 10: 1 beyond 3σ; EWMA beyond its
  // limit".
  struct Violation {
    QPointF at;
    QString text;
  };
  const QVector<Violation>& violations() const { return violations_; }
  // The text of the ringed point within a few pixels of pos on the canvas;
  // empty where there is none.
  QString violationAt(const QPoint& canvasPos) const;

  // The canvas's tooltips: violationAt the pointer.
  bool eventFilter(QObject* object, QEvent* event) override;

  // No more date ticks than their labels fit side by side at the plot's
  // width: a report's small plot has room for a few, the window's for more.
  // Here, not on a resize event: a report's plot is never shown, and a
  // hidden widget gets its resize events only when it is.
  void replot() override;

 private:
  QVector<Violation> violations_;
};

}  // namespace rinscal::report
