#include "rinscal/ui/path/observability_panel.h"

#include <QHelpEvent>
#include <QLabel>
#include <QPainter>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/nav/imu.h"
#include "rinscal/report/calibration_text.h"
#include "rinscal/ui/common/worker_thread.h"

namespace rinscal::ui {

namespace {

// The 30 parameters' names, the delay's (state 39) and the temperature coefficients' (40-45).
QString paramName(int state) { return QString::fromLatin1(calibration_state_name(state)); }

const char* kExplain =
    "Observability = -log10(sigma ratio), sigma ratio = posterior / prior 1-sigma of the parameter after\n"
    "this path (covariance study of the filter with noise only, paper §3.3; the bias-temperature\n"
    "coefficients only over a stated temperature rise).\n"
    "0: the path tells nothing about it, 1: its uncertainty shrinks ten times, 2: a hundred times, 3+: a\n"
    "thousand times or more. Red: not excited (sigma ratio above 0.5); amber: less than tenfold.";

}  // namespace

ObservabilitySummary summarise_observability(const ObservabilityResult& result) {
  ObservabilitySummary s;
  const int studied = result.temperature_studied ? kNumStates : kStatesWithoutTemperature;
  for (int state = idx::CALIB; state < studied; ++state) {
    const double ratio = result.sigma_ratio[state];
    const bool excited =
        std::find(result.not_excited.begin(), result.not_excited.end(), state) == result.not_excited.end();
    const double decades = ratio > 0.0 ? -std::log10(ratio) : kMaxObservability;
    s.bars.append({paramName(state), ratio, std::clamp(decades, 0.0, kMaxObservability), excited});
  }
  for (int state : result.not_excited) s.notExcited << paramName(state);
  for (const auto& [i, j] : result.coupled)
    s.coupled << QStringLiteral("%1 ~ %2").arg(paramName(i), paramName(j));
  s.notExcitedText = s.notExcited.isEmpty()
                         ? QObject::tr("every parameter is excited")
                         : QObject::tr("not excited: %1").arg(s.notExcited.join(QStringLiteral(", ")));
  s.coupledText = s.coupled.isEmpty() ? QObject::tr("no coupled pairs")
                                      : QObject::tr("coupled: %1").arg(s.coupled.join(QStringLiteral(", ")));
  // Per group, the largest predicted sigma over the group's shipped limit.
  const AcceptanceLimits limits = default_limits();
  const CalibVector sigma = result.predicted_sigma.to_vector();
  double worst = 0.0;
  int worstGroup = 0;
  QStringList details;
  for (int g = 0; g < kNumParamGroups; ++g) {
    const auto group = static_cast<ParamGroup>(g);
    double largest = 0.0;
    for (int i = 0; i < kNumCalibParams; ++i)
      if (group_of_parameter(i) == g) largest = std::max(largest, sigma[i]);
    const ParamUnit unit = param_group_unit(group);
    const auto max = limits.groups[g].max_sigma;
    details << QStringLiteral("%1: %2 %3 (%4)")
                   .arg(report::paramGroupTitle(group),
                        report::formatUserValue(largest / unit.si_per_unit, group),
                        QString::fromLatin1(unit.unit), report::formatLimit(limits.groups[g], group));
    if (max && largest / *max > worst) {
      worst = largest / *max;
      worstGroup = g;
    }
  }
  s.predictionText = QObject::tr("Predicted calibration 1-sigma: at most %1 % of the default limits (%2)")
                         .arg(100.0 * worst, 0, 'f', 0)
                         .arg(report::paramGroupTitle(static_cast<ParamGroup>(worstGroup)));
  s.predictionDetails = details.join(QLatin1Char('\n'));
  return s;
}

ObservabilityRunner::ObservabilityRunner(QObject* parent) : QObject(parent) {
  qRegisterMetaType<rinscal::ObservabilityResult>();
  debounce_.setSingleShot(true);
  debounce_.setInterval(500);
  connect(&debounce_, &QTimer::timeout, this, &ObservabilityRunner::start);
}

ObservabilityRunner::~ObservabilityRunner() = default;  // the analysis thread is a child: waited for

void ObservabilityRunner::schedule(const RotationPath& path) {
  pending_ = path;
  ++generation_;
  debounce_.start();
}

void ObservabilityRunner::start() {
  if (running_) return;  // onFinished() starts the newest path
  const auto problems = validate(pending_, default_gimbal_limits());
  if (!problems.empty()) {
    Q_EMIT unavailable(tr("The path has %n problem(s); fix them to see its observability.", nullptr,
                          static_cast<int>(problems.size())));
    return;
  }
  running_ = true;
  runGeneration_ = generation_;
  Q_EMIT started();
  const RotationPath path = pending_;
  const Site site = site_;
  startWorker<ObservabilityResult>(
      this, [path, site] { return analyse_observability(path, site); },
      [this](const ObservabilityResult& result) { onFinished(result); });
}

void ObservabilityRunner::onFinished(const ObservabilityResult& result) {
  running_ = false;
  if (runGeneration_ == generation_) {
    Q_EMIT finished(result);
  } else if (!debounce_.isActive()) {
    start();  // the path changed while we computed: the result is stale
  }
}

ObservabilityBars::ObservabilityBars(QWidget* parent) : QWidget(parent) {
  setToolTip(QString::fromLatin1(kExplain));
  setMouseTracking(true);
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Expanding);
}

void ObservabilityBars::setBars(const QVector<ObservabilityBar>& bars) {
  bars_ = bars;
  stale_ = false;
  update();
}

void ObservabilityBars::setStale(bool stale) {
  stale_ = stale;
  update();
}

QSize ObservabilityBars::sizeHint() const { return {300, 30 * 15 + 30}; }
QSize ObservabilityBars::minimumSizeHint() const { return {220, 30 * 9 + 24}; }

namespace {
struct BarGeometry {
  int top, rowH, labelW, barX, barW;
};
BarGeometry geometryFor(const QWidget* w, int n, const QFontMetrics& fm) {
  BarGeometry g;
  g.top = 6;
  g.rowH = std::max(8, (w->height() - g.top - fm.height() - 8) / std::max(1, n));
  g.labelW = fm.horizontalAdvance(QStringLiteral("accel.misalignment.yz")) + 10;
  g.barX = g.labelW;
  g.barW = std::max(40, w->width() - g.barX - fm.horizontalAdvance(QStringLiteral("0.000")) - 14);
  return g;
}
}  // namespace

int ObservabilityBars::barAt(const QPoint& p) const {
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() * 0.85);
  const BarGeometry g = geometryFor(this, bars_.size(), QFontMetrics(f));
  const int i = (p.y() - g.top) / g.rowH;
  return p.y() >= g.top && i >= 0 && i < bars_.size() ? i : -1;
}

bool ObservabilityBars::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip) {
    auto* he = static_cast<QHelpEvent*>(e);
    const int i = barAt(he->pos());
    if (i >= 0) {
      const ObservabilityBar& b = bars_[i];
      QToolTip::showText(
          he->globalPos(),
          tr("%1: observability %2 decades (sigma ratio %3)%4\n\n%5")
              .arg(b.name, QString::number(b.value, 'f', 2), QString::number(b.sigma_ratio, 'f', 3),
                   b.excited ? QString() : tr(", not excited"), QString::fromLatin1(kExplain)),
          this);
      return true;
    }
  }
  return QWidget::event(e);
}

void ObservabilityBars::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(252, 253, 255));
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() * 0.85);
  p.setFont(f);
  const QFontMetrics fm(f);
  if (bars_.isEmpty()) {
    p.setPen(QColor(110, 118, 130));
    p.drawText(rect(), Qt::AlignCenter, tr("Computing observability..."));
    return;
  }
  const BarGeometry g = geometryFor(this, bars_.size(), fm);
  const int axisY = g.top + g.rowH * bars_.size();
  // Grid at every decade.
  const int decades = static_cast<int>(kMaxObservability);
  for (int k = 0; k <= decades; ++k) {
    const int x = g.barX + g.barW * k / decades;
    p.setPen(QPen(QColor(222, 227, 234), 1));
    p.drawLine(x, g.top, x, axisY);
    // Every label when they fit, else the ends only.
    const bool fits = g.barW / decades > fm.horizontalAdvance(QStringLiteral("×1000")) + 6;
    if (!fits && k != 0 && k != decades) continue;
    p.setPen(QColor(110, 118, 130));
    const int labelW = fm.horizontalAdvance(QStringLiteral("×1000")) + 4;
    const int left = k == decades && !fits ? x - labelW + 4 : x - labelW / 2;
    p.drawText(QRect(left, axisY + 2, labelW, fm.height()), Qt::AlignCenter,
               QStringLiteral("×%1").arg(std::pow(10.0, k)));
  }
  for (int i = 0; i < bars_.size(); ++i) {
    const ObservabilityBar& b = bars_[i];
    const int y = g.top + i * g.rowH;
    if (!b.excited) p.fillRect(QRect(0, y, width(), g.rowH), QColor(253, 232, 230));
    p.setPen(b.excited ? QColor(40, 46, 56) : QColor(170, 30, 20));
    p.drawText(QRect(4, y, g.labelW - 8, g.rowH), Qt::AlignVCenter | Qt::AlignRight, b.name);
    QColor c = !b.excited ? QColor(214, 69, 56) : b.value >= 1.0 ? QColor(46, 139, 87) : QColor(222, 160, 40);
    if (stale_) c.setAlpha(90);
    const int h = std::max(3, g.rowH - 4);
    p.fillRect(QRectF(g.barX, y + (g.rowH - h) / 2.0, g.barW * b.value / kMaxObservability, h), c);
    p.setPen(QColor(70, 78, 90));
    p.drawText(QRect(g.barX + g.barW + 4, y, 60, g.rowH), Qt::AlignVCenter | Qt::AlignLeft,
               QString::number(b.value, 'f', 2));
  }
}

ObservabilityPanel::ObservabilityPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(8, 6, 8, 8);
  layout->setSpacing(4);
  status_ = new QLabel(tr("Observability per parameter: -log10(posterior/prior sigma)"), this);
  status_->setObjectName(QStringLiteral("observabilityStatus"));
  status_->setWordWrap(true);
  status_->setToolTip(QString::fromLatin1(kExplain));
  bars_ = new ObservabilityBars(this);
  bars_->setObjectName(QStringLiteral("observabilityBars"));
  notExcited_ = new QLabel(this);
  notExcited_->setObjectName(QStringLiteral("notExcitedLabel"));
  notExcited_->setWordWrap(true);
  coupled_ = new QLabel(this);
  coupled_->setObjectName(QStringLiteral("coupledLabel"));
  coupled_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addWidget(bars_, 1);
  prediction_ = new QLabel(this);
  prediction_->setObjectName(QStringLiteral("predictionLabel"));
  prediction_->setWordWrap(true);
  layout->addWidget(notExcited_);
  layout->addWidget(coupled_);
  layout->addWidget(prediction_);

  connect(&runner_, &ObservabilityRunner::started, this, [this] {
    bars_->setStale(true);
    status_->setText(tr("Computing observability..."));
  });
  connect(&runner_, &ObservabilityRunner::finished, this, &ObservabilityPanel::showResult);
  connect(&runner_, &ObservabilityRunner::unavailable, this, [this](const QString& why) {
    bars_->setStale(true);
    status_->setText(why);
  });
}

void ObservabilityPanel::showResult(const ObservabilityResult& result) {
  summary_ = summarise_observability(result);
  hasResult_ = true;
  bars_->setBars(summary_.bars);
  status_->setText(
      tr("Uncertainty reduction per parameter, -log10(posterior/prior sigma); hover for details"));
  notExcited_->setText(summary_.notExcitedText);
  notExcited_->setStyleSheet(summary_.notExcited.isEmpty()
                                 ? QStringLiteral("color: #2e7d4f;")
                                 : QStringLiteral("color: #b3261e; font-weight: bold;"));
  coupled_->setText(summary_.coupledText);
  prediction_->setText(summary_.predictionText);
  prediction_->setToolTip(summary_.predictionDetails);
  coupled_->setStyleSheet(summary_.coupled.isEmpty() ? QStringLiteral("color: #2e7d4f;")
                                                     : QStringLiteral("color: #9a5b00;"));
  Q_EMIT updated();
}

}  // namespace rinscal::ui
