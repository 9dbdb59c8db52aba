#include "rinscal/ui/calibration/results_view.h"

#include <QApplication>
#include <QClipboard>
#include <QFileInfo>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>

#include "rinscal/io/document/compensation_file.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/math/units.h"
#include "rinscal/report/calibration_report.h"
#include "rinscal/report/calibration_text.h"
#include "rinscal/report/noise_text.h"
#include "rinscal/ui/common/fixed_pitch_font.h"
#include "rinscal/ui/window/dialog_provider.h"

namespace rinscal::ui {
namespace {

const QColor kPassInk(0x1b, 0x6e, 0x2e), kPassFill(0xe3, 0xf2, 0xe6), kFailInk(0xa3, 0x16, 0x16),
    kFailFill(0xfb, 0xe4, 0xe4), kGroupInk(0x55, 0x55, 0x55);

QString dash() { return QStringLiteral("\u2014"); }

}  // namespace

QString sessionStateText(db::SessionState s) {
  switch (s) {
    case db::SessionState::Complete:
      return ResultsTableModel::tr("complete");
    case db::SessionState::Aborted:
      return ResultsTableModel::tr("aborted");
    case db::SessionState::Failed:
      return ResultsTableModel::tr("failed");
    case db::SessionState::Recording:
      break;
  }
  return ResultsTableModel::tr("recording");
}

QString sessionSourceText(db::SessionSource s) {
  switch (s) {
    case db::SessionSource::Device:
      return ResultsTableModel::tr("device");
    case db::SessionSource::Log:
      return ResultsTableModel::tr("log");
    case db::SessionSource::Simulation:
      break;
  }
  return ResultsTableModel::tr("simulation");
}

QString parameterCaption(int i) {
  const QString name = QString::fromLatin1(calib_param_names()[i]);
  const QString group = report::paramGroupTitle(calib_param_units()[i].group)
                            .replace(QStringLiteral("Accelerometer"), QStringLiteral("Accel."));
  return group + QLatin1Char(' ') + name.mid(name.lastIndexOf(QLatin1Char('.')) + 1);
}

ResultsTableModel::ResultsTableModel(QObject* parent)
    : QAbstractTableModel(parent), order_(report::table4Order()) {}

void ResultsTableModel::setOutcome(const std::optional<CalibrationOutcome>& outcome) {
  beginResetModel();
  outcome_ = outcome;
  endResetModel();
}

int ResultsTableModel::parameterAt(int row) const { return order_[static_cast<std::size_t>(row)]; }

int ResultsTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !outcome_ ? 0 : static_cast<int>(order_.size());
}

int ResultsTableModel::columnCount(const QModelIndex& parent) const {
  if (parent.isValid()) return 0;
  return outcome_ && outcome_->truth ? ColumnCount : Truth;
}

QString ResultsTableModel::cell(int row, int column) const {
  const int i = parameterAt(row);
  const ParamUnit& u = calib_param_units()[i];
  const double k = u.si_per_unit;
  const ParamVerdict& v = outcome_->acceptance.parameters[i];
  const CalibrationResult& r = *outcome_->result;
  const double estimate = r.estimate.to_vector()[i], sigma = r.sigma.to_vector()[i];
  switch (column) {
    case Parameter:
      return parameterCaption(i);
    case Unit:
      return QString::fromLatin1(u.unit);
    case Estimate:
      return report::formatUserValue(estimate / k, u.group);
    case Sigma:
      return report::formatUserValue(sigma / k, u.group);
    case Active:
      return outcome_->previous ? report::formatUserValue(outcome_->previous->to_vector()[i] / k, u.group)
                                : dash();
    case Change:
      return outcome_->previous
                 ? report::formatUserValue((estimate - outcome_->previous->to_vector()[i]) / k, u.group)
                 : dash();
    case Limit:
      return report::formatLimit(v.limit, u.group);
    case Verdict:
      if (!outcome_->hasAcceptance)
        return outcome_->state == db::SessionState::Aborted ? tr("aborted") : dash();
      return v.passed ? tr("PASS") : v.guard_decided ? tr("FAIL (guard band)") : tr("FAIL");
    case Truth:
      return outcome_->truth ? report::formatUserValue(outcome_->truth->to_vector()[i] / k, u.group) : dash();
    case Error:
      if (!outcome_->truth) return dash();
      return QString::number((estimate - outcome_->truth->to_vector()[i]) / sigma, 'f', 2);
    default:
      return {};
  }
}

QVariant ResultsTableModel::data(const QModelIndex& index, int role) const {
  if (!outcome_ || !index.isValid()) return {};
  const int i = parameterAt(index.row());
  const ParamVerdict& v = outcome_->acceptance.parameters[i];
  const bool judged = outcome_->hasAcceptance;
  switch (role) {
    case Qt::DisplayRole:
      return cell(index.row(), index.column());
    case Qt::TextAlignmentRole:
      if (index.column() == Parameter || index.column() == Limit || index.column() == Unit)
        return int(Qt::AlignLeft | Qt::AlignVCenter);
      if (index.column() == Verdict) return int(Qt::AlignCenter);
      return int(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::BackgroundRole:
      if (index.column() == Verdict && judged) return v.passed ? kPassFill : kFailFill;
      return {};
    case Qt::ForegroundRole: {
      if (index.column() == Verdict && judged) return v.passed ? kPassInk : kFailInk;
      if ((index.column() == Sigma && v.sigma_failed) || (index.column() == Change && v.change_failed))
        return kFailInk;
      if (index.column() == Unit || index.column() == Limit) return kGroupInk;
      return {};
    }
    case Qt::FontRole: {
      QFont f;
      if (index.column() == Verdict) f.setBold(true);
      if (index.column() >= Estimate && index.column() != Limit && index.column() != Verdict)
        f = fixedPitchFont();
      return f;
    }
    case Qt::ToolTipRole:
      return QStringLiteral("%1 (%2)\n%3")
          .arg(QString::fromLatin1(calib_param_names()[i]), QString::fromLatin1(calib_param_units()[i].unit),
               QString::fromStdString(v.reason));
    default:
      return {};
  }
}

QVariant ResultsTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case Sigma:
        return tr("1-sigma of the filter after the first complete pass");
      case Active:
        return tr("The unit's active parameter set before this session");
      case Change:
        return tr("Estimate minus the active set");
      case Limit:
        return tr("\u03c3: maximum 1-sigma; |\u0394|: maximum change");
      case Error:
        return tr("(estimate - truth) / 1-sigma");
      default:
        return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  static const char* const names[] = {
      QT_TR_NOOP("Parameter"),  QT_TR_NOOP("Unit"),   QT_TR_NOOP("Estimate"), QT_TR_NOOP("1-sigma"),
      QT_TR_NOOP("Active set"), QT_TR_NOOP("Change"), QT_TR_NOOP("Verdict"),  QT_TR_NOOP("Limit"),
      QT_TR_NOOP("Truth"),      "Error/\u03c3"};
  return section >= 0 && section < ColumnCount ? tr(names[section]) : QVariant();
}

QString ResultsTableModel::guardBandText(const AcceptanceResult& a) {
  QStringList decided;
  for (int i = 0; i < kNumCalibParams; ++i)
    if (a.parameters[i].guard_decided) decided << QString::fromLatin1(calib_param_names()[i]);
  return decided.isEmpty()
             ? tr("Guard band %1\u03c3 on the change limits: it decided no row").arg(a.guard_band_sigma)
             : tr("Guard band %1\u03c3 on the change limits: it decided %2")
                   .arg(a.guard_band_sigma)
                   .arg(decided.join(QStringLiteral(", ")));
}

QString ResultsTableModel::certificateText(const CertificateVerdict& c) {
  const QString number = QString::fromStdString(c.number), date = QString::fromStdString(c.session_date),
                due = QString::fromStdString(c.due);
  if (c.state == CertificateState::Valid)
    return tr("Stand certificate %1 valid on %2 (due %3)").arg(number, date, due);
  const QString state = c.state == CertificateState::Overdue
                            ? tr("Stand certificate %1 OVERDUE on %2 (due %3)")
                            : tr("Stand certificate %1 not yet issued on %2");
  return state.arg(number, date, due) +
         (c.rejects ? tr(": rejected") : tr(": flagged, not rejected by these limits"));
}

QString ResultsTableModel::toText() const {
  if (!outcome_) return {};
  const int cols = columnCount(), rows = rowCount();
  std::vector<int> width(static_cast<std::size_t>(cols), 0);
  for (int c = 0; c < cols; ++c) {
    width[static_cast<std::size_t>(c)] = headerData(c, Qt::Horizontal).toString().size();
    for (int r = 0; r < rows; ++r)
      width[static_cast<std::size_t>(c)] = std::max(width[static_cast<std::size_t>(c)], cell(r, c).size());
  }
  auto line = [&](auto text) {
    QStringList parts;
    for (int c = 0; c < cols; ++c) {
      const QString t = text(c);
      const int w = width[static_cast<std::size_t>(c)];
      parts << (c == Parameter || c == Unit || c == Limit ? t.leftJustified(w) : t.rightJustified(w));
    }
    return parts.join(QStringLiteral("  ")).trimmed() + QLatin1Char('\n');
  };
  QString out = tr("RINScal calibration: unit %1, operator %2, %3, session %4, %5\n")
                    .arg(outcome_->unitSerial, outcome_->operatorName,
                         report::schemeText(outcome_->scheme, outcome_->rounds),
                         outcome_->sessionId ? QString::number(*outcome_->sessionId) : tr("not archived"),
                         sessionStateText(outcome_->state));
  if (outcome_->hasAcceptance)
    out += tr("Verdict: %1 against %2\n")
               .arg(outcome_->acceptance.passed ? tr("ACCEPTED") : tr("REJECTED"), outcome_->limitsName);
  if (outcome_->hasAcceptance && outcome_->acceptance.guard_band_sigma > 0.0)
    out += guardBandText(outcome_->acceptance) + QLatin1Char('\n');
  if (outcome_->hasAcceptance && outcome_->acceptance.certificate.judged)
    out += certificateText(outcome_->acceptance.certificate) + QLatin1Char('\n');
  out += line([&](int c) { return headerData(c, Qt::Horizontal).toString(); });
  for (int r = 0; r < rows; ++r) out += line([&](int c) { return cell(r, c); });
  return out;
}

QString ResultsTableModel::toCsv() const {
  if (!outcome_) return {};
  auto quote = [](QString s) {
    if (s == dash()) return QString();
    if (s.contains(QLatin1Char(',')) || s.contains(QLatin1Char('"')))
      s = QLatin1Char('"') + s.replace(QLatin1Char('"'), QStringLiteral("\"\"")) + QLatin1Char('"');
    return s;
  };
  QStringList header;
  header << QStringLiteral("name");
  for (int c = 0; c < columnCount(); ++c) header << quote(headerData(c, Qt::Horizontal).toString());
  QString out = header.join(QLatin1Char(',')) + QLatin1Char('\n');
  for (int r = 0; r < rowCount(); ++r) {
    QStringList row;
    row << QString::fromLatin1(calib_param_names()[parameterAt(r)]);
    for (int c = 0; c < columnCount(); ++c) row << quote(cell(r, c));
    out += row.join(QLatin1Char(',')) + QLatin1Char('\n');
  }
  return out;
}

ResultsView::ResultsView(DialogProvider* dialogs, QWidget* parent) : QWidget(parent), dialogs_(dialogs) {
  setObjectName(QStringLiteral("resultsView"));
  model_ = new ResultsTableModel(this);
  verdict_ = new QLabel(this);
  verdict_->setObjectName(QStringLiteral("verdictLabel"));
  verdict_->setAlignment(Qt::AlignCenter);
  verdict_->setMinimumHeight(34);
  verdict_->setWordWrap(true);
  header_ = new QLabel(this);
  header_->setObjectName(QStringLiteral("resultsHeader"));
  header_->setWordWrap(true);
  header_->setTextFormat(Qt::PlainText);
  noise_ = new QLabel(this);
  noise_->setObjectName(QStringLiteral("resultsNoise"));
  noise_->setWordWrap(true);
  noise_->setTextFormat(Qt::PlainText);
  temperature_ = new QLabel(this);
  temperature_->setObjectName(QStringLiteral("resultsTemperature"));
  temperature_->setWordWrap(true);
  temperature_->setTextFormat(Qt::PlainText);
  table_ = new QTableView(this);
  table_->setObjectName(QStringLiteral("resultsTable"));
  table_->setModel(model_);
  table_->setAlternatingRowColors(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setWordWrap(false);

  auto button = [this](const char* name, const QString& text, const QString& tip) {
    auto* b = new QPushButton(text, this);
    b->setObjectName(QLatin1String(name));
    b->setToolTip(tip);
    return b;
  };
  // Copy and export as menus: the dock may share its width with the gimbal view.
  copy_ = button("copyButton", tr("Copy"), tr("The table to the clipboard"));
  auto* copyMenu = new QMenu(copy_);
  copyText_ = copyMenu->addAction(tr("As aligned &text"), this, &ResultsView::copyText);
  copyText_->setObjectName(QStringLiteral("actionCopyText"));
  copyCsv_ = copyMenu->addAction(tr("As &CSV"), this, &ResultsView::copyCsv);
  copyCsv_->setObjectName(QStringLiteral("actionCopyCsv"));
  copy_->setMenu(copyMenu);
  export_ = button("exportButton", tr("Export"), tr("Files for the archive, the navigation computer and QA"));
  auto* exportMenu = new QMenu(export_);
  json_ = exportMenu->addAction(tr("Parameter set (&JSON)..."), this, &ResultsView::exportJson);
  json_->setObjectName(QStringLiteral("actionExportJson"));
  json_->setToolTip(tr("The parameter set with 1-sigma (rinscal-params/1)"));
  compensation_ = exportMenu->addAction(tr("&Compensation file..."), this, &ResultsView::exportCompensation);
  compensation_->setObjectName(QStringLiteral("actionExportCompensation"));
  compensation_->setToolTip(tr("The compensation for the navigation computer (rinscal-compensation 1)"));
  report_ = exportMenu->addAction(tr("PDF &report..."), this, &ResultsView::exportReport);
  report_->setObjectName(QStringLiteral("actionExportPdfReport"));
  report_->setToolTip(tr("The acceptance report, as rinscal --batch --report"));
  export_->setMenu(exportMenu);
  activate_ = button("makeActiveButton", tr("Make active for this unit"),
                     tr("Write this set as the unit's active parameter set (asks first; audited)"));
  // Making the set active in a row of its own: beside copy and export it
  // would widen the dock past its share of the window's first-start size.
  auto* buttons = new QGridLayout;
  buttons->addWidget(copy_, 0, 0);
  buttons->addWidget(export_, 0, 1);
  buttons->setColumnStretch(2, 1);
  buttons->addWidget(activate_, 1, 0, 1, 3, Qt::AlignRight);

  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(6, 6, 6, 6);
  v->addWidget(verdict_);
  v->addWidget(header_);
  v->addWidget(noise_);
  v->addWidget(temperature_);
  v->addWidget(table_, 1);
  v->addLayout(buttons);

  connect(activate_, &QPushButton::clicked, this, &ResultsView::makeActive);
  clear();
}

void ResultsView::clear() {
  model_->setOutcome(std::nullopt);
  verdict_->setText(tr("No results yet"));
  verdict_->setStyleSheet(QStringLiteral("QLabel { color: #666; font-size: 13pt; border: 1px solid #ccc; }"));
  header_->clear();
  noise_->clear();
  noise_->hide();
  temperature_->clear();
  temperature_->hide();
  updateButtons();
}

void ResultsView::setOutcome(const CalibrationOutcome& o) {
  model_->setOutcome(o);
  const auto& a = o.acceptance;
  QString text, style;
  if (o.state == db::SessionState::Aborted) {
    text = tr("ABORTED \u2014 estimates so far, not judged");
    style = QStringLiteral("color: #8a5a00; background: #fff4d6; border: 1px solid #e0b050;");
  } else if (o.state == db::SessionState::Failed) {
    text = tr("FAILED \u2014 %1").arg(QString::fromStdString(o.result ? o.result->error : std::string()));
    style = QStringLiteral("color: #a31616; background: #fbe4e4; border: 1px solid #d08080;");
  } else if (a.passed) {
    text = tr("ACCEPTED against %1 \u2014 all %2 parameters within the limits")
               .arg(o.limitsName)
               .arg(kNumCalibParams);
    style = QStringLiteral("color: #1b6e2e; background: #e3f2e6; border: 1px solid #7fbf8f;");
  } else if (a.model_check_failed()) {
    text = a.failed_count() == 0
               ? tr("REJECTED against %1 \u2014 the data show an effect the error model leaves out")
                     .arg(o.limitsName)
               : tr("REJECTED against %1 \u2014 %2 of %3 parameters outside the limits, and the data show an "
                    "effect the error model leaves out")
                     .arg(o.limitsName)
                     .arg(a.failed_count())
                     .arg(kNumCalibParams);
    style = QStringLiteral("color: #a31616; background: #fbe4e4; border: 1px solid #d08080;");
  } else if (!a.consistency_problems.empty()) {
    text = a.failed_count() == 0
               ? tr("REJECTED against %1 \u2014 the sigma is not consistent with the data").arg(o.limitsName)
               : tr("REJECTED against %1 \u2014 %2 of %3 parameters outside the limits, and the sigma is "
                    "not consistent with the data")
                     .arg(o.limitsName)
                     .arg(a.failed_count())
                     .arg(kNumCalibParams);
    style = QStringLiteral("color: #a31616; background: #fbe4e4; border: 1px solid #d08080;");
  } else if (a.failed_count() == 0 && a.certificate.rejects) {
    text = tr("REJECTED against %1 \u2014 the stand's calibration certificate is not valid on the session's "
              "date")
               .arg(o.limitsName);
    style = QStringLiteral("color: #a31616; background: #fbe4e4; border: 1px solid #d08080;");
  } else {
    text = tr("REJECTED against %1 \u2014 %2 of %3 parameters outside the limits")
               .arg(o.limitsName)
               .arg(a.failed_count())
               .arg(kNumCalibParams);
    style = QStringLiteral("color: #a31616; background: #fbe4e4; border: 1px solid #d08080;");
  }
  if (o.hasAcceptance && a.guard_band_sigma > 0.0)
    text += QLatin1Char('\n') + ResultsTableModel::guardBandText(a);
  if (o.hasAcceptance && a.certificate.judged && a.certificate.state != CertificateState::Valid)
    text += QLatin1Char('\n') + ResultsTableModel::certificateText(a.certificate);
  verdict_->setText(text);
  verdict_->setStyleSheet(QStringLiteral("QLabel { font-size: 13pt; font-weight: bold; %1 }").arg(style));
  QStringList h;
  h << tr("Unit %1").arg(o.unitSerial) << tr("operator %1").arg(o.operatorName)
    << report::schemeText(o.scheme, o.rounds);
  if (o.durationS > 0) h << tr("%1 s of data").arg(o.durationS, 0, 'f', 0);
  h << (o.sessionId ? tr("archive session %1").arg(*o.sessionId) : tr("not archived"));
  h << (o.previous ? tr("compared with the active set of session %1").arg(o.previousSession.value_or(0))
                   : tr("no active set to compare with"));
  header_->setText(h.join(QStringLiteral(" \u00b7 ")));
  // The data against the error model (model_check.h), for a run that made the check.
  const QString modelCheck =
      a.model_check.made
          ? QStringLiteral("\n") + tr("Model check: %1").arg(report::modelCheckText(a.model_check))
          : QString();
  if (o.noiseKnown && o.result) {
    const NoiseReport& n = o.result->noise;
    QString noise = tr("Noise: ARW %1 deg/\u221ah (%2), VRW %3 ug/\u221aHz (%4).")
                        .arg(units::to_deg_per_sqrt_h(n.gyro_arw_rad_sqrt_s), 0, 'g', 3)
                        .arg(report::noiseOriginText(n.gyro_origin))
                        .arg(units::to_ug_per_sqrt_hz(n.accel_vrw_m_s_sqrt_s), 0, 'g', 3)
                        .arg(report::noiseOriginText(n.accel_origin));
    const std::vector<std::string>& problems = o.result->consistency.problems;
    if (o.state != db::SessionState::Complete)
      noise += tr(" Consistency: not judged.");
    else if (problems.empty())
      noise += tr(" Consistency: the sigma agrees with the data.");
    else
      noise += tr(" Consistency: FAILED, not accepted on its sigma:");
    for (const std::string& p : problems) noise += QStringLiteral("\n\u2022 ") + QString::fromStdString(p);
    noise_->setText(noise + modelCheck);
    noise_->setStyleSheet(problems.empty() && !a.model_check_failed() ? QString()
                                                                      : QStringLiteral("color: #a31616;"));
  } else {
    noise_->setText(tr("Noise: not recorded with this session.") + modelCheck);
    noise_->setStyleSheet(a.model_check_failed() ? QStringLiteral("color: #a31616;")
                                                 : QStringLiteral("color: #666;"));
  }
  noise_->show();
  const SessionTemperature& t = o.result ? o.result->temperature : SessionTemperature{};
  temperature_->setText(tr("Temperature: %1.").arg(report::temperatureText(t)));
  temperature_->setStyleSheet(t.known() ? QString() : QStringLiteral("color: #666;"));
  temperature_->show();
  table_->resizeColumnsToContents();
  updateButtons();
}

void ResultsView::updateButtons() {
  const bool have = model_->outcome().has_value();
  const bool complete = have && model_->outcome()->state == db::SessionState::Complete;
  copy_->setEnabled(have);
  export_->setEnabled(have);
  for (QAction* a : {copyText_, copyCsv_, json_, compensation_}) a->setEnabled(have);
  report_->setEnabled(complete);
  activate_->setEnabled(complete && model_->outcome()->sessionId && archive_);
}

void ResultsView::copyText() { QApplication::clipboard()->setText(model_->toText()); }
void ResultsView::copyCsv() { QApplication::clipboard()->setText(model_->toCsv()); }

QString ResultsView::askFile(const QString& caption, const QString& filter, const QString& suffix) {
  QString f = dialogs_->saveFileName(this, caption, QString(), filter);
  if (!f.isEmpty() && QFileInfo(f).suffix().isEmpty()) f += suffix;
  return f;
}

bool ResultsView::exportJson() {
  if (!model_->outcome()) return false;
  const QString f =
      askFile(tr("Export parameter set"), tr("Parameter sets (*.json)"), QStringLiteral(".json"));
  if (f.isEmpty()) return false;
  try {
    const CalibrationResult& r = *model_->outcome()->result;
    save_params({r.estimate, r.sigma}, QFile::encodeName(f).toStdString());
  } catch (const std::exception& e) {
    dialogs_->error(this, tr("Cannot export"), QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool ResultsView::exportCompensation() {
  if (!model_->outcome()) return false;
  const QString f = askFile(tr("Export compensation file"), tr("Compensation files (*.comp *.txt)"),
                            QStringLiteral(".comp"));
  if (f.isEmpty()) return false;
  try {
    save_compensation(model_->outcome()->result->estimate, QFile::encodeName(f).toStdString());
  } catch (const std::exception& e) {
    dialogs_->error(this, tr("Cannot export"), QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool ResultsView::exportReport() {
  if (!model_->outcome()) return false;
  const QString f =
      askFile(tr("Export acceptance report"), tr("PDF documents (*.pdf)"), QStringLiteral(".pdf"));
  if (f.isEmpty()) return false;
  const QString err = report::writeCalibrationPdf(reportData(*model_->outcome()), f);
  if (!err.isEmpty()) {
    dialogs_->error(this, tr("Cannot write the report"), err);
    return false;
  }
  return true;
}

bool ResultsView::makeActive() {
  const auto& o = model_->outcome();
  if (!o || !o->sessionId || !archive_) return false;
  if (dialogs_->question(this, tr("Make active for this unit"),
                         tr("Make the parameter set of session %1 the active set of unit %2?\n\n"
                            "The navigation computer's compensation should then be updated; the change is "
                            "recorded in the audit trail.")
                             .arg(*o->sessionId)
                             .arg(o->unitSerial)) != QMessageBox::Yes)
    return false;
  for (const db::ParameterSetRecord& p : archive_->parameterSets(*o->sessionId)) {
    if (p.kind != db::ParameterKind::Estimate) continue;
    if (!archive_->activateParameterSet(p.id)) {
      dialogs_->error(this, tr("Cannot activate"), archive_->lastError());
      return false;
    }
    Q_EMIT activated(*o->sessionId);
    return true;
  }
  dialogs_->error(this, tr("Cannot activate"), tr("Session %1 has no estimate.").arg(*o->sessionId));
  return false;
}

}  // namespace rinscal::ui
