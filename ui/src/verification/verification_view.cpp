#include "rinscal/ui/verification/verification_view.h"

#include <QComboBox>
#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>
#include <limits>
#include <vector>

#include "rinscal/db/provenance.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/math/units.h"
#include "rinscal/report/noise_text.h"
#include "rinscal/report/verification_plot.h"
#include "rinscal/report/verification_report.h"
#include "rinscal/report/verification_text.h"
#include "rinscal/ui/calibration/calibration_run.h"
#include "rinscal/ui/calibration/limits_chooser.h"
#include "rinscal/ui/window/dialog_provider.h"

namespace rinscal::ui {
namespace {

enum ParameterItem { FromResults, FromFile, ChooseFile };

QString number(double x, int decimals) { return QString::number(x, 'f', decimals); }

}  // namespace

VerificationView::VerificationView(DialogProvider* dialogs, VerificationController* controller,
                                   QWidget* parent)
    : QWidget(parent), dialogs_(dialogs), controller_(controller) {
  setObjectName(QStringLiteral("verificationView"));
  log_ = new QLineEdit(this);
  log_->setObjectName(QStringLiteral("verificationLog"));
  log_->setPlaceholderText(
      tr("a native log (.rlog) or IMU CSV; File \u203a Open log puts the open log here"));
  auto* browse = new QPushButton(tr("Browse..."), this);
  browse->setObjectName(QStringLiteral("verificationBrowse"));
  params_ = new QComboBox(this);
  params_->setObjectName(QStringLiteral("verificationParameters"));
  // A session's name can be long: the combo elides it, its tooltip and the
  // list show it whole, and the dock keeps to the window's first-start size.
  params_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  params_->setMinimumContentsLength(20);
  connect(params_, &QComboBox::currentTextChanged, params_, &QComboBox::setToolTip);
  limits_ = new LimitsChooser(dialogs, this);
  limits_->setObjectName(QStringLiteral("verificationLimits"));
  run_ = new QPushButton(tr("Verify"), this);
  run_->setObjectName(QStringLiteral("verificationRun"));
  run_->setToolTip(tr("Navigate the log freely with the parameters and without, and compare"));
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName(QStringLiteral("verificationCancel"));
  report_ = new QPushButton(tr("Report..."), this);
  report_->setObjectName(QStringLiteral("verificationReport"));
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 0);  // the log is streamed: its length is known at its end
  progress_->setMaximumHeight(12);
  progress_->setTextVisible(false);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("verificationStatus"));
  status_->setWordWrap(true);
  status_->setTextFormat(Qt::PlainText);
  verdict_ = new QLabel(this);
  verdict_->setObjectName(QStringLiteral("verificationVerdict"));
  verdict_->setTextFormat(Qt::PlainText);
  consistency_ = new QLabel(this);
  consistency_->setObjectName(QStringLiteral("verificationConsistency"));
  consistency_->setTextFormat(Qt::PlainText);
  consistency_->setWordWrap(true);
  figures_ = new QTableWidget(0, 2, this);
  figures_->setObjectName(QStringLiteral("verificationFigures"));
  figures_->setHorizontalHeaderLabels({tr("With the parameters"), tr("Uncompensated")});
  figures_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  figures_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  figures_->setSelectionMode(QAbstractItemView::NoSelection);
  figures_->setFocusPolicy(Qt::NoFocus);

  auto* logRow = new QHBoxLayout;
  logRow->addWidget(log_, 1);
  logRow->addWidget(browse);
  auto* form = new QFormLayout;
  form->addRow(tr("Log:"), logRow);
  form->addRow(tr("Parameters:"), params_);
  form->addRow(tr("Limits:"), limits_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);
  buttons->addWidget(report_);
  auto* plots = new QWidget(this);
  plotSlot_ = new QVBoxLayout(plots);
  plotSlot_->setContentsMargins(0, 0, 0, 0);
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(6, 6, 6, 6);
  v->addLayout(form);
  v->addLayout(buttons);
  v->addWidget(status_);
  v->addWidget(verdict_);
  v->addWidget(consistency_);
  v->addWidget(plots, 1);
  v->addWidget(figures_);

  poll_ = new QTimer(this);
  poll_->setInterval(200);
  connect(poll_, &QTimer::timeout, this, [this] {
    status_->setText(
        tr("Navigating: %1 h of the log done...").arg(controller_->navigatedS() / 3600.0, 0, 'f', 2));
  });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = dialogs_->openFileName(this, tr("Log to verify with"), log_->text(),
                                             tr("Logs (*.rlog *.csv);;All files (*)"));
    if (!f.isEmpty()) setLog(f, std::nullopt);
  });
  connect(log_, &QLineEdit::textEdited, this, [this] { import_.reset(); });
  connect(params_, qOverload<int>(&QComboBox::activated), this, &VerificationView::onParametersActivated);
  connect(run_, &QPushButton::clicked, this, &VerificationView::run);
  connect(cancel_, &QPushButton::clicked, controller_, &VerificationController::cancel);
  connect(report_, &QPushButton::clicked, this, [this] {
    const QString f = dialogs_->saveFileName(this, tr("Verification report"), QString(), tr("PDF (*.pdf)"));
    if (f.isEmpty()) return;
    const QString err = exportReport(f);
    if (!err.isEmpty()) dialogs_->error(this, tr("Verification report"), err);
  });
  connect(controller_, &VerificationController::started, this, [this] { setRunning(true); });
  connect(controller_, &VerificationController::finished, this, &VerificationView::showOutcome);
  connect(controller_, &VerificationController::archiveError, this,
          [this](const QString& message) { dialogs_->error(this, tr("Archive"), message); });
  rebuildParameters(-1);
  setRunning(false);
  report_->setEnabled(false);
  status_->setText(
      tr("Verification by free inertial navigation: a log of hours on the static base with "
         "the rotation modulation running (rinscal --batch --simulate --scenario "
         "verification.json writes one), navigated without position updates."));
}

void VerificationView::setLog(const QString& fileName, const std::optional<LogImport>& import) {
  log_->setText(fileName);
  import_ = import;
}

void VerificationView::setResults(const CalibrationOutcome& o) {
  if (!o.result || o.state != db::SessionState::Complete) return;
  fromResults_ = Parameters{o.result->estimate, o.result->sigma,
                            o.sessionId ? tr("session %1").arg(*o.sessionId) : tr("the results shown"),
                            o.sessionId, o.unitSerial};
  rebuildParameters(FromResults);
}

bool VerificationView::chooseParametersFile(const QString& fileName) {
  try {
    const ParameterSet p = load_params(QFile::encodeName(fileName).toStdString());
    fromFile_ = Parameters{p.value, p.sigma, QFileInfo(fileName).fileName(), std::nullopt, QString()};
    rebuildParameters(FromFile);
    return true;
  } catch (const std::exception& e) {
    dialogs_->error(this, tr("Parameters"), QString::fromStdString(e.what()));
    rebuildParameters(-1);
    return false;
  }
}

void VerificationView::rebuildParameters(int select) {
  const int keep = select >= 0 ? select : params_->currentData().toInt();
  params_->clear();
  if (fromResults_) {
    const QString unit =
        fromResults_->unitSerial.isEmpty() ? QString() : tr(", unit %1").arg(fromResults_->unitSerial);
    params_->addItem(tr("Results shown: %1%2").arg(fromResults_->name, unit), FromResults);
  }
  if (fromFile_) params_->addItem(tr("File: %1").arg(fromFile_->name), FromFile);
  params_->addItem(tr("Choose a parameters file (rinscal-params/1)..."), ChooseFile);
  const int at = params_->findData(keep);
  params_->setCurrentIndex(at >= 0 && keep != ChooseFile ? at : 0);
}

void VerificationView::onParametersActivated(int index) {
  if (params_->itemData(index).toInt() != ChooseFile) return;
  const QString f = dialogs_->openFileName(this, tr("Parameters to verify"), QString(),
                                           tr("Parameter sets (*.json);;All files (*)"));
  if (f.isEmpty() || !chooseParametersFile(f)) rebuildParameters(-1);
}

std::optional<VerificationJob> VerificationView::job(QString* error) const {
  const int item = params_->currentData().toInt();
  const std::optional<Parameters>& chosen = item == FromResults ? fromResults_ : fromFile_;
  const Parameters* p = item != ChooseFile && chosen ? &*chosen : nullptr;
  if (log_->text().isEmpty()) {
    *error = tr("Choose the log to navigate.");
    return std::nullopt;
  }
  if (!p) {
    *error = tr("Choose the parameters to verify: run or open a calibration, or a parameters file.");
    return std::nullopt;
  }
  VerificationJob job;
  job.logFile = log_->text();
  job.import = import_;
  job.parameters = p->values;
  job.sigma = p->sigma;
  job.parametersName = p->name;
  job.sessionId = p->sessionId;
  job.limits = limits_->limits();
  return job;
}

bool VerificationView::run() {
  QString error;
  const std::optional<VerificationJob> j = job(&error);
  if (!j) {
    dialogs_->error(this, tr("Cannot verify"), error);
    return false;
  }
  return controller_->start(*j);
}

void VerificationView::setRunning(bool running) {
  run_->setEnabled(!running);
  cancel_->setEnabled(running);
  progress_->setVisible(running);
  if (running) {
    status_->setText(tr("Navigating..."));
    poll_->start();
  } else {
    poll_->stop();
  }
}

void VerificationView::showOutcome(const VerificationOutcome& o) {
  setRunning(false);
  if (!o.verification) {
    status_->setText(
        o.cancelled
            ? tr("Cancelled after %1 h of the log.").arg(controller_->navigatedS() / 3600.0, 0, 'f', 2)
            : o.error);
    return;
  }
  for (auto*& p : plots_) {
    delete p;
    p = nullptr;
  }
  shownOutcome_ = o;
  const Verification& v = *o.verification;
  const VerificationSummary &c = v.compensated.summary, &u = v.uncompensated.summary;
  for (int i = 0; i < 2; ++i) {
    auto* plot = new report::VerificationPlot(v.compensated, v.uncompensated,
                                              i == 0 ? report::VerificationPlot::Quantity::RadialError
                                                     : report::VerificationPlot::Quantity::Heading,
                                              this);
    plot->setObjectName(i == 0 ? QStringLiteral("verificationPositionPlot")
                               : QStringLiteral("verificationHeadingPlot"));
    plot->setMinimumHeight(200);
    plotSlot_->addWidget(plot);
    plot->replot();
    plots_[static_cast<std::size_t>(i)] = plot;
  }
  struct Row {
    QString name;
    double with, without;  // without: NaN where the nominal model has no such figure
    int decimals;
  };
  std::vector<Row> rows = {
      {tr("Radial error growth (nmi/h)"), units::to_nmi_per_h(c.drift_m_s), units::to_nmi_per_h(u.drift_m_s),
       4},
      {tr("Noise-limited expectation (nmi/h)"), units::to_nmi_per_h(c.predicted_drift_m_s),
       units::to_nmi_per_h(u.predicted_drift_m_s), 4},
      {tr("Largest radial error (m)"), c.max_position_error_m, u.max_position_error_m, 1},
      {tr("Final radial error (m)"), c.final_position_error_m, u.final_position_error_m, 1},
      {tr("Final heading error (arcsec)"), units::to_arcsec(c.final_heading_error_rad),
       units::to_arcsec(u.final_heading_error_rad), 1},
      {tr("Largest heading error (arcsec)"), units::to_arcsec(c.max_heading_error_rad),
       units::to_arcsec(u.max_heading_error_rad), 1},
  };
  if (c.with_calibration) {
    // The nominal model has no parameters, so no uncertainty of them. The
    // band of the radial error plot shows the RMS over time.
    rows.insert(rows.begin() + 2, {tr("With the calibration's uncertainty (nmi/h)"),
                                   units::to_nmi_per_h(c.with_calibration->drift_m_s),
                                   std::numeric_limits<double>::quiet_NaN(), 4});
  }
  figures_->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < figures_->rowCount(); ++r) {
    figures_->setVerticalHeaderItem(r, new QTableWidgetItem(rows[r].name));
    for (int col = 0; col < 2; ++col) {
      const double x = col == 0 ? rows[r].with : rows[r].without;
      auto* item =
          new QTableWidgetItem(std::isnan(x) ? QStringLiteral("\u2014") : number(x, rows[r].decimals));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      figures_->setItem(r, col, item);
    }
  }
  figures_->resizeRowsToContents();
  int h = figures_->horizontalHeader()->sizeHint().height() + 2 * figures_->frameWidth();
  for (int r = 0; r < figures_->rowCount(); ++r) h += figures_->rowHeight(r);
  figures_->setFixedHeight(h);
  QString where = o.job.parametersName;
  if (o.verificationId) where += tr(", archived with session %1").arg(*o.job.sessionId);
  const NoiseReport& noise = v.compensated.noise;
  status_->setText(tr("%1: %2 h at %3 Hz, aligned on %4 s, then %5 h of free navigation with %6. "
                      "Sensor noise of the expectation: ARW %7 deg/\u221ah (%8), VRW %9 ug/\u221aHz (%10).")
                       .arg(QFileInfo(o.job.logFile).fileName())
                       .arg(v.duration_s / 3600.0, 0, 'f', 2)
                       .arg(v.rate_hz, 0, 'g', 6)
                       .arg(v.compensated.alignment_s, 0, 'f', 0)
                       .arg(c.navigation_s / 3600.0, 0, 'f', 2)
                       .arg(where)
                       .arg(units::to_deg_per_sqrt_h(noise.gyro_arw_rad_sqrt_s), 0, 'g', 3)
                       .arg(report::noiseOriginText(noise.gyro_origin))
                       .arg(units::to_ug_per_sqrt_hz(noise.accel_vrw_m_s_sqrt_s), 0, 'g', 3)
                       .arg(report::noiseOriginText(noise.accel_origin)));
  verdict_->setText(tr("Drift limit (%1): %2 \u2014 %3")
                        .arg(o.job.limits.name, QString::fromStdString(o.verdict.reason),
                             o.verdict.passed ? tr("ACCEPTED") : tr("REJECTED")));
  verdict_->setStyleSheet(o.verdict.passed ? QStringLiteral("color: #1b6e20; font-weight: bold;")
                                           : QStringLiteral("color: #a31616; font-weight: bold;"));
  consistency_->setText(report::consistencyText(v.consistency, v.compensated));
  consistency_->setStyleSheet(v.consistency.state == VerificationConsistency::Consistent
                                  ? QStringLiteral("color: #1b6e20;")
                              : v.consistency.state == VerificationConsistency::NotConsistent
                                  ? QStringLiteral("color: #a31616; font-weight: bold;")
                                  : QStringLiteral("color: #606060;"));
  report_->setEnabled(true);
}

QString VerificationView::exportReport(const QString& fileName) {
  if (!shownOutcome_) return tr("no verification to report");
  const VerificationOutcome& o = *shownOutcome_;
  const Verification& v = *o.verification;
  report::VerificationReportData rd;
  rd.unitSerial = QString::fromStdString(o.header.unit_serial.empty() ? "unknown" : o.header.unit_serial);
  rd.operatorName = db::loginName();
  rd.softwareVersion = QStringLiteral("rinscal ") + db::softwareVersion();
  rd.createdUtc = QDateTime::currentDateTimeUtc();
  rd.site = o.header.site;
  rd.logName = QFileInfo(o.job.logFile).fileName();
  rd.parametersName = o.job.parametersName;
  rd.durationS = v.duration_s;
  rd.rateHz = v.rate_hz;
  rd.compensated = &v.compensated;
  rd.uncompensated = &v.uncompensated;
  rd.verdict = o.verdict;
  rd.consistency = v.consistency;
  rd.limitsName = o.job.limits.name;
  return report::writeVerificationPdf(rd, fileName);
}

}  // namespace rinscal::ui
