#pragma once
// Observability of the edited path per calibration parameter (paper §3.3),
// from core analyse_observability(), recomputed in the background after edits.

#include <QObject>
#include <QStringList>
#include <QTimer>
#include <QVector>
#include <QWidget>
#include <memory>

#include "rinscal/calibration/observability.h"
#include "rinscal/nav/earth.h"

class QLabel;

namespace rinscal::ui {

// What the panel draws, from a result (pure, tested without a display).
inline constexpr double kMaxObservability = 3.0;
struct ObservabilityBar {
  QString name;        // calib_param_names(), e.g. "accel.scale.y"
  double sigma_ratio;  // posterior / prior sigma (1: nothing learnt)
  // -log10(sigma_ratio), clamped to [0, kMaxObservability]: decades by which the
  // path shrinks the a-priori uncertainty (1: ten times, 2: a hundred times).
  double value;
  bool excited;  // not in not_excited
};
struct ObservabilitySummary {
  QVector<ObservabilityBar> bars;  // the 30 calibration parameters in state order
  QStringList notExcited;          // names
  QStringList coupled;             // "a ~ b"
  QString notExcitedText;          // "not excited: a, b" or "every parameter is excited"
  QString coupledText;             // "coupled: a ~ b, ..." or "no coupled pairs"
  // The predicted calibration 1-sigma against the shipped limits: the
  // largest ratio's group and percentage, and every group (tooltip).
  QString predictionText;
  QString predictionDetails;
};
ObservabilitySummary summarise_observability(const ObservabilityResult& result);

// Runs analyse_observability on a worker thread, debounced: schedule() after
// each edit, the last path wins, results of superseded paths are dropped.
class ObservabilityRunner : public QObject {
  Q_OBJECT

 public:
  explicit ObservabilityRunner(QObject* parent = nullptr);
  ~ObservabilityRunner() override;
  void setSite(const Site& site) { site_ = site; }
  void setDebounceMs(int ms) { debounce_.setInterval(ms); }
  bool isBusy() const { return debounce_.isActive() || running_; }
  int generation() const { return generation_; }

 public Q_SLOTS:
  void schedule(const RotationPath& path);

 Q_SIGNALS:
  void started();
  void finished(const rinscal::ObservabilityResult& result);
  // The path cannot be analysed (validate() found problems); no result.
  void unavailable(const QString& reason);

 private:
  void start();
  void onFinished(const ObservabilityResult& result);

  Site site_;
  RotationPath pending_;
  int generation_ = 0;     // of the newest scheduled path
  int runGeneration_ = 0;  // of the path being analysed
  bool running_ = false;
  QTimer debounce_;
};

// Horizontal bars, one per parameter, painted with QPainter.
class ObservabilityBars : public QWidget {
  Q_OBJECT

 public:
  explicit ObservabilityBars(QWidget* parent = nullptr);
  void setBars(const QVector<ObservabilityBar>& bars);
  void setStale(bool stale);
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* e) override;  // per-bar tooltips

 private:
  int barAt(const QPoint& p) const;
  QVector<ObservabilityBar> bars_;
  bool stale_ = false;
};

class ObservabilityPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ObservabilityPanel(QWidget* parent = nullptr);
  ObservabilityRunner* runner() { return &runner_; }
  const ObservabilitySummary& summary() const { return summary_; }
  bool hasResult() const { return hasResult_; }

 public Q_SLOTS:
  void setPath(const rinscal::RotationPath& path) { runner_.schedule(path); }

 Q_SIGNALS:
  void updated();  // a new result is shown

 private:
  void showResult(const ObservabilityResult& result);
  ObservabilityRunner runner_;
  ObservabilityBars* bars_;
  QLabel* status_;
  QLabel* notExcited_;
  QLabel* coupled_;
  QLabel* prediction_;
  ObservabilitySummary summary_;
  bool hasResult_ = false;
};

}  // namespace rinscal::ui

Q_DECLARE_METATYPE(rinscal::ObservabilityResult)
