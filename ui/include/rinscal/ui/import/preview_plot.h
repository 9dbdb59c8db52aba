#pragma once
// The import dialog's preview: the first samples of the log as the profile
// reads them, as rates (gyros deg/s, accelerometers m/s^2) and gimbal angles
// (deg) over time, three Qwt plots, and a fourth of the IMU temperature
// (degC) when the profile maps one. The curves are views of the preview's
// samples (docs/design.md §9.9), each increment over the interval since the
// previous stamp, as the reader made it from the log's rates.

#include <QWidget>
#include <memory>

#include "rinscal/ui/import/import_preview.h"

class QwtPlot;

namespace rinscal::ui {

class ImportPreviewPlot : public QWidget {
  Q_OBJECT

 public:
  explicit ImportPreviewPlot(QWidget* parent = nullptr);
  // Null (or no samples) clears the plots.
  void setPreview(std::shared_ptr<const ImportPreview> preview);
  QwtPlot* gyroPlot() const { return plots_[0]; }
  QwtPlot* accelPlot() const { return plots_[1]; }
  QwtPlot* gimbalPlot() const { return plots_[2]; }
  QwtPlot* temperaturePlot() const { return plots_[3]; }

 private:
  QwtPlot* plots_[4] = {};
  std::shared_ptr<const ImportPreview> preview_;
};

}  // namespace rinscal::ui
