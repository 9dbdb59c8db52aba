#include "rinscal/ui/device/device_panel.h"

#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "rinscal/ui/calibration/limits_chooser.h"
#include "rinscal/ui/common/form_scroll_area.h"
#include "rinscal/ui/window/station_dialog.h"

namespace rinscal::ui {

QString identityText(const link::Identify& id) {
  return DevicePanel::tr("%1 (%2), %3 Hz")
      .arg(QString::fromStdString(id.serial), QString::fromStdString(id.model))
      .arg(id.rate_hz, 0, 'f', 0);
}

QString linkStatsText(const device::LinkStats& s) {
  QString t =
      QStringLiteral("%1, %2 frames/s, %3 frames, %4 CRC errors, %5 sequence gaps (%6 frames missing)")
          .arg(s.connected ? QStringLiteral("up") : QStringLiteral("down"))
          .arg(s.framesPerSecond, 0, 'f', 0)
          .arg(s.frames)
          .arg(s.crcErrors)
          .arg(s.sequenceGaps)
          .arg(s.missingFrames);
  if (s.connects > 1) t += QStringLiteral(", %1 reconnections").arg(s.connects - 1);
  if (!s.lastError.isEmpty()) t += QStringLiteral("; last error: %1").arg(s.lastError);
  return t;
}

QString sessionText(const device::DeviceSessionProgress& p) {
  QString t = toString(p.state);
  if (p.state == device::DeviceSessionProgress::State::Recording ||
      p.state == device::DeviceSessionProgress::State::Calibrating || p.samples > 0)
    t += QStringLiteral(": t = %1 / %2 s, %3 samples, step %4 of %5, %6 gap(s), %7 sample(s) missing")
             .arg(p.dataTimeS, 0, 'f', 1)
             .arg(p.endS, 0, 'f', 0)
             .arg(p.samples)
             .arg(p.stepsSent)
             .arg(p.steps)
             .arg(p.timeGaps)
             .arg(p.missingSamples);
  return t;
}

QString behindText(const device::DeviceSessionProgress& p) {
  if (!p.calibrating) return QStringLiteral("filter: idle");
  switch (p.calibration.phase) {
    case Phase::Alignment:
      return QStringLiteral("filter: waiting for data up to t_c / aligning");
    case Phase::Reverse:
      return QStringLiteral("filter: reverse pass, t = %1 s").arg(p.calibration.data_time_s, 0, 'f', 0);
    case Phase::Forward:
      return QStringLiteral("filter: %1 s behind real time").arg(p.calibration.behind_s, 0, 'f', 1);
  }
  return {};
}

QString verdictText(const AcceptanceResult& a, const QString& limitsName, bool archived, bool madeActive,
                    const QString& unitSerial) {
  QString t = QStringLiteral("%1 against %2")
                  .arg(a.passed ? QStringLiteral("ACCEPTED") : QStringLiteral("REJECTED"), limitsName);
  QStringList why;
  if (a.failed_count() > 0)
    why << QStringLiteral("%1 of %2 parameters outside the limits")
               .arg(a.failed_count())
               .arg(kNumCalibParams);
  if (!a.consistency_problems.empty()) why << QStringLiteral("the sigma not consistent with the data");
  if (a.model_check_failed()) why << QStringLiteral("an effect the error model leaves out");
  if (!why.isEmpty()) t += QStringLiteral(" (%1)").arg(why.join(QStringLiteral(", ")));
  if (madeActive)
    t += QStringLiteral("; now the active parameter set of %1").arg(unitSerial);
  else if (!archived)
    t += QStringLiteral("; not archived, no active set changed");
  else
    t += QStringLiteral("; the active parameter set of %1 is unchanged").arg(unitSerial);
  return t;
}

DevicePanel::DevicePanel(DialogProvider* dialogs, QWidget* parent) : QWidget(parent) {
  endpoint_ = new QLineEdit(QStringLiteral("tcp://127.0.0.1:4001"), this);
  endpoint_->setObjectName(QStringLiteral("deviceEndpoint"));
  endpoint_->setToolTip(tr("tcp://HOST:PORT or serial:///dev/ttyUSB0?baud=115200&parity=none"));
  // Empty: the session names the recording in the archive's recordings
  // folder after the unit and its start, as `rinscal --batch --device` does.
  logFile_ = new QLineEdit(this);
  logFile_->setPlaceholderText(tr("the archive's recordings folder"));
  logFile_->setObjectName(QStringLiteral("deviceLogFile"));
  tc_ = new QDoubleSpinBox(this);
  tc_->setRange(0.0, 86400.0);
  tc_->setSuffix(QStringLiteral(" s"));
  tc_->setSpecialValueText(tr("end of path"));
  tc_->setToolTip(tr("The reverse pass starts when the data reach t_c"));
  limits_ = new LimitsChooser(dialogs, this);
  connect_ = new QPushButton(tr("Connect"), this);
  start_ = new QPushButton(tr("Start session"), this);
  stop_ = new QPushButton(tr("Stop"), this);
  identity_ = new QLabel(tr("not connected"), this);
  link_ = new QLabel(this);
  sessionState_ = new QLabel(this);
  behind_ = new QLabel(this);
  verdict_ = new QLabel(this);
  error_ = new QLabel(this);
  for (QLabel* l : {identity_, link_, sessionState_, behind_, verdict_, error_}) {
    l->setWordWrap(true);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  }
  identity_->setObjectName(QStringLiteral("deviceIdentity"));
  link_->setObjectName(QStringLiteral("deviceLinkStats"));
  sessionState_->setObjectName(QStringLiteral("deviceSessionState"));
  behind_->setObjectName(QStringLiteral("deviceBehind"));
  verdict_->setObjectName(QStringLiteral("deviceVerdict"));

  auto* form = new QFormLayout;
  // In a narrow dock a label goes above its field rather than widen the dock.
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);
  form->addRow(tr("Unit at"), endpoint_);
  form->addRow(tr("Record to"), logFile_);
  form->addRow(tr("t_c"), tc_);
  form->addRow(tr("Limits"), limits_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(connect_);
  buttons->addWidget(start_);
  buttons->addWidget(stop_);
  auto* info = new QFormLayout;
  info->addRow(tr("Unit"), identity_);
  info->addRow(tr("Link"), link_);
  info->addRow(tr("Session"), sessionState_);
  info->addRow(tr("Calibration"), behind_);
  info->addRow(tr("Verdict"), verdict_);
  // In a scroll area: in the window's first-start share the wrapped link and
  // session lines can need more height than the dock has, and are never cut.
  auto* content = new QWidget(this);
  auto* layout = new QVBoxLayout(content);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addLayout(info);
  layout->addWidget(error_);
  layout->addStretch();
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(formScrollArea(content, this));

  connect(connect_, &QPushButton::clicked, this, &DevicePanel::connectDevice);
  connect(start_, &QPushButton::clicked, this, &DevicePanel::startSession);
  connect(stop_, &QPushButton::clicked, this, &DevicePanel::stopSession);
  updateButtons();
}

DevicePanel::~DevicePanel() = default;

void DevicePanel::updateButtons() {
  using S = device::DeviceSessionProgress::State;
  const S s = session_ ? session_->state() : S::Idle;
  const bool ended = s == S::Idle || s == S::Complete || s == S::Failed || s == S::Aborted;
  connect_->setEnabled(ended);
  endpoint_->setEnabled(ended);
  start_->setEnabled(s == S::Identified);
  logFile_->setEnabled(ended || s == S::Connecting || s == S::Identified);
  limits_->setEnabled(ended || s == S::Connecting || s == S::Identified);
  stop_->setEnabled(!ended);
}

void DevicePanel::connectDevice() {
  QString err;
  const auto endpoint = device::parseEndpoint(endpoint_->text().trimmed(), &err);
  error_->setText(err);
  if (!endpoint) return;
  device::DeviceSessionSettings s;
  s.endpoint = *endpoint;
  s.path = path_;
  s.archivePath = archivePath_;
  s.station = savedStation();
  session_ = std::make_unique<device::DeviceSession>(s);
  verdict_->clear();
  connect(session_.get(), &device::DeviceSession::identified, this,
          [this] { identity_->setText(identityText(*session_->identity())); });
  connect(session_.get(), &device::DeviceSession::progressChanged, this, &DevicePanel::showProgress);
  connect(session_.get(), &device::DeviceSession::stateChanged, this,
          [this](device::DeviceSessionProgress::State st) {
            updateButtons();
            Q_EMIT sessionStateChanged(st);
          });
  connect(session_.get(), &device::DeviceSession::gimbalAngles, this, &DevicePanel::gimbalAngles);
  connect(session_.get(), &device::DeviceSession::message, this, &DevicePanel::message);
  connect(session_.get(), &device::DeviceSession::finished, this,
          [this](device::DeviceSessionProgress::State st) {
            if (!session_->endReason().isEmpty()) error_->setText(session_->endReason());
            if (st == device::DeviceSessionProgress::State::Complete)
              verdict_->setText(verdictText(session_->acceptance(),
                                            QString::fromStdString(session_->limitsName()),
                                            session_->archiveSessionId().has_value(), session_->madeActive(),
                                            QString::fromStdString(session_->header().unit_serial)));
            updateButtons();
            Q_EMIT sessionFinished(st);
          });
  identity_->setText(tr("connecting to %1...").arg(endpoint->toUrl()));
  session_->connectDevice();
  updateButtons();
}

void DevicePanel::startSession() {
  if (!session_) return;
  // The recording choices are taken now: the path and log file of this moment.
  const QString log = logFile_->text().trimmed();
  if (!log.isEmpty()) QDir().mkpath(QFileInfo(log).absolutePath());
  session_->setRecording(log, path_, tc_->value());
  const ChosenLimits& limits = limits_->limits();
  session_->setLimits(limits.limits, limits.json, limits.name);
  session_->start();
  logFile_->setText(session_->settings().logFile);  // the name the session chose
  updateButtons();
  Q_EMIT sessionStarted();
}

void DevicePanel::stopSession() {
  if (session_) session_->abort(tr("stopped by the operator"));
  updateButtons();
}

void DevicePanel::showProgress(const device::DeviceSessionProgress& p) {
  link_->setText(linkStatsText(p.link));
  sessionState_->setText(sessionText(p));
  behind_->setText(behindText(p));
  Q_EMIT sessionProgress(p);
}

}  // namespace rinscal::ui
