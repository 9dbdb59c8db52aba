#include "rinscal/ui/archive/archive_browser.h"

#include <QComboBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHash>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>

#include "rinscal/report/calibration_text.h"
#include "rinscal/ui/archive/fleet_view.h"
#include "rinscal/ui/archive/unit_history_view.h"
#include "rinscal/ui/calibration/results_view.h"
#include "rinscal/ui/common/fixed_pitch_font.h"
#include "rinscal/ui/window/dialog_provider.h"

namespace rinscal::ui {
namespace {

const QColor kFailInk(0xa3, 0x16, 0x16), kFailFill(0xfb, 0xe4, 0xe4), kPassInk(0x1b, 0x6e, 0x2e);

std::optional<ImuErrors> estimateOf(const db::Archive& archive, qint64 sessionId) {
  for (const db::ParameterSetRecord& p : archive.parameterSets(sessionId))
    if (p.kind == db::ParameterKind::Estimate) return p.parameters().value;
  return std::nullopt;
}

}  // namespace

namespace {

// The compensated drift of a stored rinscal-verify/1 (nmi/h).
double verifiedDrift(const db::VerificationRecord& v) {
  return QJsonDocument::fromJson(v.resultJson.toUtf8())
      .object()
      .value(QStringLiteral("compensated"))
      .toObject()
      .value(QStringLiteral("drift_nmi_per_h"))
      .toDouble();
}

}  // namespace

SessionListModel::SessionListModel(QObject* parent) : QAbstractTableModel(parent) { programStartUtc(); }

QDateTime SessionListModel::programStartUtc() {
  static const QDateTime start = QDateTime::currentDateTimeUtc();
  return start;
}

void SessionListModel::refresh(const db::Archive& archive, const db::SessionFilter& filter) {
  beginResetModel();
  archive_ = &archive;
  filter_ = filter;
  rows_.clear();
  atEnd_ = false;
  rows_ = readPage();
  endResetModel();
}

void SessionListModel::clear() {
  beginResetModel();
  archive_ = nullptr;
  atEnd_ = true;
  rows_.clear();
  endResetModel();
}

bool SessionListModel::canFetchMore(const QModelIndex& parent) const { return !parent.isValid() && !atEnd_; }

void SessionListModel::fetchMore(const QModelIndex& parent) {
  if (!canFetchMore(parent)) return;
  const QList<Row> page = readPage();
  if (page.isEmpty()) return;
  beginInsertRows({}, rows_.size(), rows_.size() + page.size() - 1);
  rows_.append(page);
  endInsertRows();
}

QList<SessionListModel::Row> SessionListModel::readPage() {
  QList<Row> page;
  std::optional<db::SessionCursor> after;
  if (!rows_.isEmpty())
    after = db::SessionCursor{rows_.constLast().record.startedUtc, rows_.constLast().record.id};
  const QList<db::SessionRecord> sessions = archive_->listSessions(filter_, after, kPageSize);
  // A page shorter than asked for is the last; so is one the archive could not read.
  atEnd_ = sessions.size() < kPageSize || !archive_->lastError().isEmpty();
  QList<qint64> ids;
  for (const db::SessionRecord& r : sessions) ids << r.id;
  // The page's verdicts and verifications in two queries, not two per row.
  QHash<qint64, bool> passed;
  for (const db::AcceptanceRecord& a : archive_->acceptanceResults(ids)) passed.insert(a.sessionId, a.passed);
  QHash<qint64, QList<db::VerificationRecord>> verifications;
  for (const db::VerificationRecord& v : archive_->verifications(ids)) verifications[v.sessionId].append(v);
  for (const db::SessionRecord& r : sessions) {
    Row row{r, std::nullopt, std::nullopt, false, QString(), QStringList()};
    for (const db::VerificationRecord& v : verifications.value(r.id)) {
      row.verifiedDrift = verifiedDrift(v);
      row.verifiedPassed = v.passed;
      row.verifiedText =
          tr("%1 nmi/h, %2").arg(*row.verifiedDrift, 0, 'f', 3).arg(v.passed ? tr("pass") : tr("fail"));
      row.verifiedLines << tr("%1 UTC: %2 on %3")
                               .arg(v.createdUtc.toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                                    row.verifiedText, QFileInfo(v.logPath).fileName());
    }
    if (passed.contains(r.id)) row.passed = passed.value(r.id);
    page.append(row);
  }
  return page;
}

int SessionListModel::rowOf(qint64 sessionId) const {
  for (int i = 0; i < rows_.size(); ++i)
    if (rows_[i].record.id == sessionId) return i;
  return -1;
}

int SessionListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : rows_.size();
}
int SessionListModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant SessionListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const Row& row = rows_[index.row()];
  const db::SessionRecord& r = row.record;
  if (role == Qt::DisplayRole || role == SortRole) {
    switch (index.column()) {
      case Id:
        return role == SortRole ? QVariant(r.id) : QVariant(QString::number(r.id));
      case Unit:
        return r.unitSerial;
      case Started:
        return role == SortRole ? QVariant(r.startedUtc)
                                : QVariant(r.startedUtc.toString(QStringLiteral("yyyy-MM-dd HH:mm")));
      case Operator:
        return r.operatorName;
      case Station:
        return r.station;
      case Source:
        return sessionSourceText(r.source);
      case State:
        // A session still "recording" that began before this program started
        // was cut off (the program or the machine died): say so.
        return r.state == db::SessionState::Recording && r.startedUtc < programStartUtc()
                   ? tr("interrupted")
                   : sessionStateText(r.state);
      case Verdict:
        return row.passed ? (*row.passed ? tr("accepted") : tr("rejected")) : QStringLiteral("\u2014");
      case Verified:
        if (!row.verifiedDrift) return role == SortRole ? QVariant(-1.0) : QStringLiteral("\u2014");
        return role == SortRole ? QVariant(*row.verifiedDrift) : QVariant(row.verifiedText);
      case Temperature:
        // The mean in the column, the span and rate in its tooltip.
        if (!r.temperature.known()) return role == SortRole ? QVariant(-1e9) : QStringLiteral("\u2014");
        return role == SortRole ? QVariant(r.temperature.mean_c)
                                : QVariant(QStringLiteral("%1 \u00b0C").arg(r.temperature.mean_c, 0, 'f', 2));
      default:
        return {};
    }
  }
  if (role == Qt::ForegroundRole && index.column() == Verdict && row.passed)
    return *row.passed ? kPassInk : kFailInk;
  if (role == Qt::ForegroundRole && index.column() == Verified && row.verifiedDrift)
    return row.verifiedPassed ? kPassInk : kFailInk;
  if (role == Qt::ToolTipRole && index.column() == Verified && row.verifiedDrift)
    return row.verifiedLines.join(QLatin1Char('\n'));
  if (role == Qt::ToolTipRole && index.column() == Temperature)
    return tr("Temperature: %1").arg(report::temperatureText(r.temperature));
  if (role == Qt::ToolTipRole)
    return tr("Session %1\nLog: %2\nNotes: %3\nSoftware: %4%5")
        .arg(r.id)
        .arg(r.logPath.isEmpty() ? tr("none (simulated)") : r.logPath, r.notes, r.softwareVersion,
             r.endReason.isEmpty() ? QString() : tr("\nEnded: %1").arg(r.endReason));
  return {};
}

QVariant SessionListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  static const char* const names[] = {
      QT_TR_NOOP("ID"),       QT_TR_NOOP("Unit"),       QT_TR_NOOP("Started (UTC)"), QT_TR_NOOP("Operator"),
      QT_TR_NOOP("Station"),  QT_TR_NOOP("Source"),     QT_TR_NOOP("State"),         QT_TR_NOOP("Verdict"),
      QT_TR_NOOP("Verified"), QT_TR_NOOP("Temperature")};
  return section >= 0 && section < ColumnCount ? tr(names[section]) : QVariant();
}

ParameterComparisonModel::ParameterComparisonModel(QObject* parent)
    : QAbstractTableModel(parent), order_(report::table4Order()) {}

void ParameterComparisonModel::setSets(const QString& firstName, const ImuErrors& first,
                                       const QString& secondName, const ImuErrors& second,
                                       const AcceptanceLimits& limits) {
  beginResetModel();
  has_ = true;
  firstName_ = firstName;
  secondName_ = secondName;
  first_ = first.to_vector();
  second_ = second.to_vector();
  limits_ = limits;
  endResetModel();
}

void ParameterComparisonModel::clear() {
  beginResetModel();
  has_ = false;
  endResetModel();
}

double ParameterComparisonModel::differenceUser(int i) const {
  return (second_[i] - first_[i]) / calib_param_units()[i].si_per_unit;
}

bool ParameterComparisonModel::beyondLimit(int i) const {
  const ParamLimit l = limits_.limit_for(i);
  return l.max_change && !(std::abs(second_[i] - first_[i]) <= *l.max_change);
}

int ParameterComparisonModel::beyondCount() const {
  int n = 0;
  for (int i = 0; i < kNumCalibParams; ++i) n += has_ && beyondLimit(i);
  return n;
}

int ParameterComparisonModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !has_ ? 0 : static_cast<int>(order_.size());
}
int ParameterComparisonModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant ParameterComparisonModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || !has_) return {};
  const int i = parameterAt(index.row());
  const ParamUnit& u = calib_param_units()[i];
  const bool beyond = beyondLimit(i);
  switch (role) {
    case Qt::DisplayRole:
      switch (index.column()) {
        case Parameter:
          return parameterCaption(i);
        case Unit:
          return QString::fromLatin1(u.unit);
        case First:
          return report::formatUserValue(first_[i] / u.si_per_unit, u.group);
        case Second:
          return report::formatUserValue(second_[i] / u.si_per_unit, u.group);
        case Difference:
          return report::formatUserValue(differenceUser(i), u.group);
        case Limit: {
          const ParamLimit l = limits_.limit_for(i);
          return l.max_change
                     ? QStringLiteral("|\u0394| \u2264 %1").arg(*l.max_change / u.si_per_unit, 0, 'g', 6)
                     : QStringLiteral("\u2014");
        }
        default:
          return {};
      }
    case Qt::TextAlignmentRole:
      return index.column() <= Unit || index.column() == Limit ? int(Qt::AlignLeft | Qt::AlignVCenter)
                                                               : int(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::BackgroundRole:
      return beyond ? QVariant(kFailFill) : QVariant();
    case Qt::ForegroundRole:
      return beyond && index.column() == Difference ? QVariant(kFailInk) : QVariant();
    case Qt::FontRole: {
      QFont f = index.column() >= First && index.column() <= Difference ? fixedPitchFont() : QFont();
      if (beyond && index.column() == Difference) f.setBold(true);
      return f;
    }
    default:
      return {};
  }
}

QVariant ParameterComparisonModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Parameter:
      return tr("Parameter");
    case Unit:
      return tr("Unit");
    case First:
      return firstName_;
    case Second:
      return secondName_;
    case Difference:
      return tr("Difference");
    case Limit:
      return tr("Change limit");
    default:
      return {};
  }
}

ArchiveBrowser::ArchiveBrowser(DialogProvider* dialogs, QWidget* parent)
    : QWidget(parent), dialogs_(dialogs) {
  setObjectName(QStringLiteral("archiveBrowser"));
  model_ = new SessionListModel(this);
  proxy_ = new QSortFilterProxyModel(this);
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(SessionListModel::SortRole);
  proxy_->setFilterKeyColumn(-1);
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  proxy_->setFilterRole(Qt::DisplayRole);

  unit_ = new QComboBox(this);
  unit_->setObjectName(QStringLiteral("unitFilter"));
  unit_->setMinimumContentsLength(12);
  text_ = new QLineEdit(this);
  text_->setObjectName(QStringLiteral("textFilter"));
  text_->setPlaceholderText(tr("Filter: operator, state, source, date..."));
  text_->setClearButtonEnabled(true);
  text_->setMinimumWidth(80);
  auto* refreshButton = new QPushButton(tr("Refresh"), this);
  refreshButton->setObjectName(QStringLiteral("refreshButton"));
  auto* filters = new QHBoxLayout;
  filters->addWidget(new QLabel(tr("Unit"), this));
  filters->addWidget(unit_);
  filters->addWidget(text_, 1);
  filters->addWidget(refreshButton);

  table_ = new QTableView(this);
  table_->setObjectName(QStringLiteral("sessionTable"));
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(SessionListModel::Id, Qt::DescendingOrder);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setAlternatingRowColors(true);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);

  open_ = new QPushButton(tr("Open"), this);
  open_->setObjectName(QStringLiteral("openSessionButton"));
  open_->setToolTip(tr("Show the results and the stored convergence plots (no recomputation)"));
  compare_ = new QPushButton(tr("Compare two"), this);
  compare_->setObjectName(QStringLiteral("compareButton"));
  compare_->setToolTip(tr("Select two sessions: their parameter sets side by side"));
  delete_ = new QPushButton(tr("Delete..."), this);
  delete_->setObjectName(QStringLiteral("deleteSessionButton"));
  historyButton_ = new QPushButton(tr("Unit history"), this);
  historyButton_->setObjectName(QStringLiteral("unitHistoryButton"));
  historyButton_->setToolTip(tr("Every parameter of the selected session's unit over its sessions"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(open_);
  buttons->addWidget(compare_);
  buttons->addWidget(historyButton_);
  buttons->addStretch(1);
  buttons->addWidget(delete_);

  location_ = new QLineEdit(this);
  location_->setObjectName(QStringLiteral("archiveLocationEdit"));
  location_->setPlaceholderText(tr("archive file, or postgresql://USER@HOST:PORT/DBNAME"));
  location_->setToolTip(tr(
      "A station's SQLite file, or the lab's shared archive postgresql://USER@HOST:PORT/DBNAME"
      "[?host=/socket/dir&sslmode=MODE]. The password comes from PGPASSWORD or ~/.pgpass, never from here."));
  auto* openArchive = new QPushButton(tr("Open archive"), this);
  openArchive->setObjectName(QStringLiteral("openArchiveButton"));
  auto* where = new QHBoxLayout;
  where->addWidget(new QLabel(tr("Archive"), this));
  where->addWidget(location_, 1);
  where->addWidget(openArchive);

  comparison_ = new ParameterComparisonModel(this);
  comparisonLabel_ =
      new QLabel(tr("Select two sessions and press Compare to see their parameter sets side by side."), this);
  comparisonLabel_->setObjectName(QStringLiteral("comparisonLabel"));
  comparisonLabel_->setWordWrap(true);
  comparisonTable_ = new QTableView(this);
  comparisonTable_->setObjectName(QStringLiteral("comparisonTable"));
  comparisonTable_->setModel(comparison_);
  comparisonTable_->verticalHeader()->hide();
  comparisonTable_->horizontalHeader()->setStretchLastSection(true);
  comparisonTable_->setAlternatingRowColors(true);

  auto* upper = new QWidget(this);
  auto* uv = new QVBoxLayout(upper);
  uv->setContentsMargins(0, 0, 0, 0);
  uv->addLayout(where);
  uv->addLayout(filters);
  uv->addWidget(table_, 1);
  uv->addLayout(buttons);
  auto* lower = new QWidget(this);
  auto* lv = new QVBoxLayout(lower);
  lv->setContentsMargins(0, 0, 0, 0);
  lv->addWidget(comparisonLabel_);
  lv->addWidget(comparisonTable_, 1);
  history_ = new UnitHistoryView(dialogs_, this);
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName(QStringLiteral("archiveTabs"));
  tabs_->addTab(lower, tr("Comparison"));
  tabs_->addTab(history_, tr("Unit history"));
  fleet_ = new FleetView(this);
  tabs_->addTab(fleet_, tr("Fleet", "the archive's units as a production lot"));
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(upper);
  split->addWidget(tabs_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(6, 6, 6, 6);
  v->addWidget(split);

  connect(refreshButton, &QPushButton::clicked, this, &ArchiveBrowser::refresh);
  connect(unit_, QOverload<int>::of(&QComboBox::activated), this, [this](int) { refresh(); });
  connect(text_, &QLineEdit::textChanged, proxy_, &QSortFilterProxyModel::setFilterFixedString);
  connect(open_, &QPushButton::clicked, this, &ArchiveBrowser::openSelected);
  connect(compare_, &QPushButton::clicked, this, &ArchiveBrowser::compareSelected);
  connect(delete_, &QPushButton::clicked, this, &ArchiveBrowser::deleteSelected);
  connect(historyButton_, &QPushButton::clicked, this, &ArchiveBrowser::showSelectedUnitHistory);
  const auto request = [this] {
    if (!location_->text().trimmed().isEmpty()) Q_EMIT archiveRequested(location_->text().trimmed());
  };
  connect(openArchive, &QPushButton::clicked, this, request);
  connect(location_, &QLineEdit::returnPressed, this, request);
  connect(table_, &QTableView::doubleClicked, this, [this](const QModelIndex&) { openSelected(); });
}

void ArchiveBrowser::setArchive(db::Archive* archive) {
  archive_ = archive;
  refresh();
}

void ArchiveBrowser::refresh() {
  const bool open = archive_ && archive_->isOpen();
  location_->setText(open ? archive_->path() : QString());
  for (QPushButton* b : {open_, compare_, delete_, historyButton_}) b->setEnabled(open);
  history_->setArchive(archive_);
  fleet_->setArchive(archive_);
  if (!open) {
    model_->clear();
    return;
  }
  const QString current = unit_->currentData().toString();
  unit_->blockSignals(true);
  unit_->clear();
  unit_->addItem(tr("All units"), QString());
  for (const db::UnitRecord& u : archive_->units()) unit_->addItem(u.serial, u.serial);
  unit_->setCurrentIndex(std::max(0, unit_->findData(current)));
  unit_->blockSignals(false);
  db::SessionFilter filter;
  filter.unitSerial = unit_->currentData().toString();
  model_->refresh(*archive_, filter);
  table_->resizeColumnsToContents();
}

QList<qint64> ArchiveBrowser::selectedIds() const {
  QList<qint64> ids;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows())
    ids << model_->sessionId(proxy_->mapToSource(i).row());
  return ids;
}

bool ArchiveBrowser::openSession(qint64 sessionId) {
  if (!archive_) return false;
  QString error;
  const auto outcome = outcomeFromArchive(*archive_, sessionId, &error);
  if (!outcome) {
    dialogs_->error(this, tr("Cannot open the session"), error);
    return false;
  }
  Q_EMIT sessionOpened(*outcome);
  return true;
}

bool ArchiveBrowser::compareSessions(qint64 first, qint64 second) {
  if (!archive_) return false;
  try {
    const auto a = estimateOf(*archive_, first), b = estimateOf(*archive_, second);
    if (!a || !b) {
      dialogs_->error(this, tr("Cannot compare"),
                      tr("Session %1 has no parameter set.").arg(!a ? first : second));
      return false;
    }
    comparison_->setSets(tr("Session %1").arg(first), *a, tr("Session %1").arg(second), *b, default_limits());
  } catch (const std::exception& e) {
    dialogs_->error(this, tr("Cannot compare"), QString::fromStdString(e.what()));
    return false;
  }
  const int beyond = comparison_->beyondCount();
  comparisonLabel_->setText(
      beyond == 0 ? tr("Session %2 minus session %1: every difference within the change limits.")
                        .arg(first)
                        .arg(second)
                  : tr("Session %2 minus session %1: %3 parameter(s) differ by more than the change limit "
                       "(highlighted).")
                        .arg(first)
                        .arg(second)
                        .arg(beyond));
  comparisonTable_->resizeColumnsToContents();
  return true;
}

bool ArchiveBrowser::deleteSession(qint64 sessionId) {
  if (!archive_) return false;
  if (dialogs_->question(this, tr("Delete session"),
                         tr("Delete session %1 with its parameter sets, acceptance results and history?\n"
                            "This cannot be undone; the deletion is recorded in the audit trail.")
                             .arg(sessionId)) != QMessageBox::Yes)
    return false;
  if (!archive_->deleteSession(sessionId)) {
    dialogs_->error(this, tr("Cannot delete the session"), archive_->lastError());
    return false;
  }
  comparison_->clear();
  refresh();
  return true;
}

void ArchiveBrowser::openSelected() {
  const QList<qint64> ids = selectedIds();
  if (!ids.isEmpty()) openSession(ids.first());
}

void ArchiveBrowser::compareSelected() {
  QList<qint64> ids = selectedIds();
  if (ids.size() != 2) {
    dialogs_->information(this, tr("Compare sessions"), tr("Select exactly two sessions to compare."));
    return;
  }
  std::sort(ids.begin(), ids.end());
  compareSessions(ids[0], ids[1]);
}

void ArchiveBrowser::showSelectedUnitHistory() {
  const QList<qint64> ids = selectedIds();
  if (!archive_ || ids.isEmpty()) return;
  if (const std::optional<db::SessionRecord> s = archive_->session(ids.front())) {
    history_->showUnit(s->unitSerial);
    tabs_->setCurrentWidget(history_);
  }
}

void ArchiveBrowser::deleteSelected() {
  for (qint64 id : selectedIds())
    if (!deleteSession(id)) break;
}

}  // namespace rinscal::ui
