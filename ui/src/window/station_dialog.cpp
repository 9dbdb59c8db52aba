#include "rinscal/ui/window/station_dialog.h"

#include <QDate>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace rinscal::ui {
namespace {

const char* kStationKey = "station/record";

QDateEdit* dateEdit(QWidget* parent, const QString& name) {
  auto* e = new QDateEdit(parent);
  e->setObjectName(name);
  e->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
  e->setCalendarPopup(true);
  e->setDate(QDate::currentDate());
  return e;
}

QLineEdit* lineEdit(QWidget* parent, const QString& name) {
  auto* e = new QLineEdit(parent);
  e->setObjectName(name);
  return e;
}

std::string iso(const QDateEdit* e) { return e->date().toString(Qt::ISODate).toStdString(); }

}  // namespace

std::optional<StationRecord> savedStation() {
  const QString text = QSettings().value(QLatin1String(kStationKey)).toString();
  if (text.isEmpty()) return std::nullopt;
  try {
    return station_from_json(text.toStdString());
  } catch (const StationError&) {
    return std::nullopt;  // a setting damaged by hand: as if none were set
  }
}

void saveStation(const std::optional<StationRecord>& station) {
  QSettings s;
  if (station)
    s.setValue(QLatin1String(kStationKey), QString::fromStdString(station_to_json(*station)));
  else
    s.remove(QLatin1String(kStationKey));
}

StationDialog::StationDialog(const std::optional<StationRecord>& station, QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("stationDialog"));
  setWindowTitle(tr("Station settings"));
  stand_ = new QGroupBox(tr("Record the stand with every session"), this);
  stand_->setObjectName(QStringLiteral("stationStand"));
  stand_->setCheckable(true);
  stand_->setChecked(station.has_value());
  make_ = lineEdit(stand_, QStringLiteral("stationMake"));
  model_ = lineEdit(stand_, QStringLiteral("stationModel"));
  serial_ = lineEdit(stand_, QStringLiteral("stationSerial"));
  resolution_ = new QDoubleSpinBox(stand_);
  resolution_->setObjectName(QStringLiteral("stationResolution"));
  resolution_->setDecimals(4);
  resolution_->setRange(0.0, 3600.0);
  resolution_->setSuffix(QStringLiteral(" arcsec"));
  number_ = lineEdit(stand_, QStringLiteral("stationCertificate"));
  issued_ = dateEdit(stand_, QStringLiteral("stationIssued"));
  due_ = dateEdit(stand_, QStringLiteral("stationDue"));
  if (station) {
    make_->setText(QString::fromStdString(station->gimbal.make));
    model_->setText(QString::fromStdString(station->gimbal.model));
    serial_->setText(QString::fromStdString(station->gimbal.serial));
    resolution_->setValue(station->encoder_resolution_arcsec);
    number_->setText(QString::fromStdString(station->certificate.number));
    issued_->setDate(QDate::fromString(QString::fromStdString(station->certificate.issued), Qt::ISODate));
    due_->setDate(QDate::fromString(QString::fromStdString(station->certificate.due), Qt::ISODate));
  }
  auto* form = new QFormLayout(stand_);
  form->addRow(tr("Gimbal or turntable make"), make_);
  form->addRow(tr("Model"), model_);
  form->addRow(tr("Serial number"), serial_);
  form->addRow(tr("Encoder resolution"), resolution_);
  form->addRow(tr("Calibration certificate"), number_);
  form->addRow(tr("Issued"), issued_);
  form->addRow(tr("Due"), due_);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("stationStatus"));
  status_->setWordWrap(true);
  buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(tr("The stand this workstation calibrates on. Each session archives it; a "
                              "session after the certificate's due date is flagged in its verdict, and "
                              "rejected when the acceptance limits say reject_overdue_certificate."),
                           this);
  intro->setWordWrap(true);
  layout->addWidget(intro);
  layout->addWidget(stand_);
  layout->addWidget(status_);
  layout->addWidget(buttons_);
  for (QLineEdit* e : {make_, model_, serial_, number_})
    connect(e, &QLineEdit::textChanged, this, &StationDialog::check);
  connect(resolution_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &StationDialog::check);
  for (QDateEdit* e : {issued_, due_}) connect(e, &QDateEdit::dateChanged, this, &StationDialog::check);
  connect(stand_, &QGroupBox::toggled, this, &StationDialog::check);
  check();
}

StationRecord StationDialog::formRecord() const {
  StationRecord s;
  s.gimbal = {make_->text().trimmed().toStdString(), model_->text().trimmed().toStdString(),
              serial_->text().trimmed().toStdString()};
  s.encoder_resolution_arcsec = resolution_->value();
  s.certificate = {number_->text().trimmed().toStdString(), iso(issued_), iso(due_)};
  return s;
}

void StationDialog::check() {
  problem_.clear();
  if (stand_->isChecked()) {
    // The format's own checks, so that the window and --station-file refuse alike.
    try {
      station_from_json(station_to_json(formRecord()));
    } catch (const StationError& e) {
      problem_ = QString::fromStdString(e.what());
    }
  }
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(problem_.isEmpty());
  if (!problem_.isEmpty()) {
    status_->setText(problem_);
    return;
  }
  if (!stand_->isChecked()) {
    status_->setText(tr("No stand is recorded: sessions carry no certificate to judge."));
    return;
  }
  const StationRecord s = formRecord();
  const QDate today = QDate::currentDate();
  const QString number = QString::fromStdString(s.certificate.number), date = today.toString(Qt::ISODate);
  switch (certificate_state(s, date.toStdString())) {
    case CertificateState::Valid:
      status_->setText(
          tr("Certificate %1: valid on %2 (due %3)").arg(number, date, due_->date().toString(Qt::ISODate)));
      break;
    case CertificateState::Overdue:
      status_->setText(
          tr("Certificate %1: overdue on %2 (due %3)").arg(number, date, due_->date().toString(Qt::ISODate)));
      break;
    case CertificateState::NotYetIssued:
      status_->setText(tr("Certificate %1: not yet issued on %2 (issued %3)")
                           .arg(number, date, issued_->date().toString(Qt::ISODate)));
      break;
  }
}

std::optional<StationRecord> StationDialog::station() const {
  if (!stand_->isChecked() || !problem_.isEmpty()) return std::nullopt;
  return formRecord();
}

}  // namespace rinscal::ui
