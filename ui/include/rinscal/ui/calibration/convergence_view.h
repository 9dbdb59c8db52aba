#pragma once
// The live convergence plots (the paper's Figures 6-9, report::convergenceFigures()):
// a grid of report::ConvergencePlot over one history vector that this view owns. New
// points are appended by value and the plots are refreshed by a coalescing
// single-shot timer (about 25 Hz), never per point. Legend items toggle their
// parameter's curves, the left button zooms (right: back), the middle button
// pans, a picker shows the value under the cursor; with a known truth the
// curves can show the error against it. A last tab plots the temperature of
// the session's log over time.

#include <QWidget>
#include <optional>
#include <vector>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/nav/imu.h"

class QCheckBox;
class QwtPlot;
class QLabel;
class QTabWidget;
class QTimer;
class QToolButton;

namespace rinscal::report {
class ConvergencePlot;
}

namespace rinscal::ui {

class DialogProvider;

class ConvergenceView : public QWidget {
  Q_OBJECT

 public:
  explicit ConvergenceView(DialogProvider* dialogs, QWidget* parent = nullptr);
  // Modest: the stacked plots would otherwise ask for more than a screen's height.
  QSize sizeHint() const override { return {640, 480}; }

  const std::vector<HistoryPoint>& history() const { return history_; }
  const std::vector<report::ConvergencePlot*>& plots() const { return plots_; }
  QTabWidget* figureTabs() const { return tabs_; }
  // Refreshes done so far (the redraws are throttled, tests count them).
  int refreshCount() const { return refreshes_; }
  QwtPlot* temperaturePlot() const { return temperature_; }
  // Interval of the coalescing redraw timer (ms, default 40).
  void setRedrawIntervalMs(int ms);

  // Curves of the parameter named `title` (e.g. "x") in plot `plot` shown or hidden,
  // as a click on its legend item does.
  void setCurveVisible(int plot, const QString& title, bool visible);
  // Writes plot `plot` as PNG, SVG or PDF (by the suffix); an empty string on success.
  QString exportPlot(int plot, const QString& fileName);

 public Q_SLOTS:
  void clear();
  void append(const std::vector<rinscal::HistoryPoint>& points);
  // Replaces the history (an archived session) and redraws at once.
  void setHistory(std::vector<rinscal::HistoryPoint> history);
  // The truth of a simulated session; enables "error against truth".
  void setTruth(const std::optional<rinscal::ImuErrors>& truth);
  void setShowError(bool on);
  // The session's temperature: titled with its summary, and over time from
  // the samples of its log (kept as at most kTemperaturePoints means of
  // consecutive samples). No samples (a simulation, a session from the
  // archive): the summary alone.
  void setTemperature(const rinscal::SessionTemperature& summary,
                      const std::vector<rinscal::ImuSample>* samples);
  void resetZoom();
  void refreshNow();

 private:
  void promptExport(int plot);
  void syncLegend(report::ConvergencePlot* plot);

  static constexpr std::size_t kTemperaturePoints = 2000;

  DialogProvider* dialogs_;
  QwtPlot* temperature_ = nullptr;
  std::vector<HistoryPoint> history_;
  std::vector<report::ConvergencePlot*> plots_;
  std::vector<std::vector<QString>> hidden_;  // per plot, titles of hidden parameters
  std::optional<ImuErrors> truth_;
  QTimer* redraw_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QCheckBox* showError_ = nullptr;
  QLabel* status_ = nullptr;
  int refreshes_ = 0;
};

}  // namespace rinscal::ui
