#pragma once
// Convergence plot of calibration parameters: estimate and 1-sigma band over
// data time, one curve per parameter and pass, the reverse pass dotted and
// the forward pass solid (the paper's Figures 6-9). The series are zero-copy
// views of the calibrator's history (docs/design.md §9.9), so the same
// widget serves the live GUI (call refresh() as points arrive) and the report.

#include <qwt_plot.h>
#include <qwt_samples.h>
#include <qwt_series_data.h>

#include <QString>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "rinscal/calibration/calibrator.h"

class QwtPlotCurve;
class QwtPlotIntervalCurve;

namespace rinscal::report {

// Points [begin, end) of a history, one state in user units, as a Qwt
// series: QPointF (t_s, estimate) for the curve, QwtIntervalSample (t_s,
// estimate - sigma, estimate + sigma) for its band.
template <typename Sample>
class HistorySeries : public QwtSeriesData<Sample> {
 public:
  HistorySeries(const std::vector<HistoryPoint>& history, std::size_t begin, std::size_t end, int state,
                double si_per_unit)
      : history_(history), begin_(begin), end_(end), state_(state), si_per_unit_(si_per_unit) {}
  void setEnd(std::size_t end) { end_ = end; }
  // Subtracted from every estimate (SI), e.g. the truth to show the error.
  void setOffset(double offset_si) {
    offset_si_ = offset_si;
    bounded_size_ = static_cast<std::size_t>(-1);  // the bounds move
  }
  size_t size() const override { return end_ - begin_; }
  Sample sample(size_t i) const override;
  QRectF boundingRect() const override {
    if (bounded_size_ != size()) {  // recomputed only when the pass has grown
      this->d_boundingRect = qwtBoundingRect(*this);
      bounded_size_ = size();
    }
    return this->d_boundingRect;
  }

 private:
  // The estimate in user units, offset removed.
  double value(const HistoryPoint& h) const { return (h.estimate[state_] - offset_si_) / si_per_unit_; }
  const std::vector<HistoryPoint>& history_;
  std::size_t begin_, end_;
  int state_;
  double si_per_unit_;
  double offset_si_ = 0.0;
  mutable std::size_t bounded_size_ = 0;  // size when d_boundingRect was computed
};

template <>
inline QPointF HistorySeries<QPointF>::sample(size_t i) const {
  const HistoryPoint& h = history_[begin_ + i];
  return {h.t_s, value(h)};
}

template <>
inline QwtIntervalSample HistorySeries<QwtIntervalSample>::sample(size_t i) const {
  const HistoryPoint& h = history_[begin_ + i];
  const double v = value(h), s = h.sigma[state_] / si_per_unit_;
  return {h.t_s, v - s, v + s};
}

using HistoryEstimateSeries = HistorySeries<QPointF>;
using HistorySigmaSeries = HistorySeries<QwtIntervalSample>;

// The figures of the paper (Figures 6-9), shared by the report and the live
// view: per figure a caption and its plots (title, parameter indices of one unit).
struct ConvergenceFigure {
  QString caption;
  std::vector<std::pair<QString, std::vector<int>>> plots;
};
std::vector<ConvergenceFigure> convergenceFigures();

// A plot's fonts in points (title bold and 15 % larger), for print (the
// report) or screen.
void setPlotFontSize(QwtPlot& plot, double points);

class ConvergencePlot : public QwtPlot {
 public:
  // `parameters`: indices into calib_param_names() (state idx::CALIB + i), all of one unit.
  // `history` must outlive the plot; it may grow between refresh() calls.
  ConvergencePlot(const std::vector<HistoryPoint>& history, std::vector<int> parameters, const QString& title,
                  QWidget* parent = nullptr);

  // Picks up points appended to the history since the last call and replots.
  void refresh();
  // Drops every curve (the history was cleared or replaced), then refreshes.
  void reset();
  // Fonts in points, for print (the report) or screen.
  void setBaseFontSize(double points);
  // With a reference (all 30 parameters, SI) the curves show estimate minus
  // reference (the error against a known truth); without, the estimate.
  void setReference(const std::optional<CalibVector>& reference);
  const std::vector<int>& parameters() const { return parameters_; }

 private:
  struct Pass {
    std::size_t begin, end;
    std::vector<HistoryEstimateSeries*> estimates;  // owned by the curves
    std::vector<HistorySigmaSeries*> sigmas;
  };
  void addPass(std::size_t begin, std::size_t end, int pass, TimeDirection direction);

  const std::vector<HistoryPoint>& history_;
  std::vector<int> parameters_;
  std::vector<Pass> passes_;
  std::optional<CalibVector> reference_;
  QString unit_;
};

}  // namespace rinscal::report
