#pragma once
// The archive browser (a dock): the sessions of the archive (a model over the
// db API) with unit, date, operator, source, state and verdict; filtered by
// unit (in the database) and by text, sorted by any column (a
// QSortFilterProxyModel). Opening a session shows its results and redraws its
// plots from the stored history; two sessions' parameter sets compare side by
// side (difference per parameter in user units, highlighted beyond the change
// limit); deleting asks first and is recorded in the audit trail by the archive.
// Below, a unit's history, and the fleet: the units that stand out of the lot.

#include <QAbstractTableModel>
#include <QList>
#include <QStringList>
#include <QWidget>
#include <optional>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/db/archive.h"
#include "rinscal/ui/calibration/calibration_run.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;
class QTabWidget;

namespace rinscal::ui {

class DialogProvider;
class FleetView;
class UnitHistoryView;

class SessionListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  // Verified: the newest verification of the session's parameters (drift and
  // verdict), every one in the tooltip.
  enum Column {
    Id,
    Unit,
    Started,
    Operator,
    Station,
    Source,
    State,
    Verdict,
    Verified,
    Temperature,
    ColumnCount
  };
  static constexpr int SortRole = Qt::UserRole + 1;
  explicit SessionListModel(QObject* parent = nullptr);

  // Sessions are read a page at a time, newest first: refresh reads the
  // first page, and the view asks for the next (fetchMore) when it scrolls
  // to the last row read, so an archive of 100,000 sessions opens as fast as
  // one of a hundred.
  static constexpr int kPageSize = 200;
  // Reads the first page of sessions (and the verdicts of each) from the
  // archive, which must outlive the model or its next refresh or clear.
  void refresh(const db::Archive& archive, const db::SessionFilter& filter = {});
  void clear();
  bool canFetchMore(const QModelIndex& parent) const override;
  void fetchMore(const QModelIndex& parent) override;
  qint64 sessionId(int row) const { return rows_[row].record.id; }
  // When this program started (first model made): older sessions still in
  // state "recording" are shown as interrupted.
  static QDateTime programStartUtc();
  int rowOf(qint64 sessionId) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  struct Row {
    db::SessionRecord record;
    std::optional<bool> passed;  // the stored verdict, none without acceptance
    // The newest verification, read once when the list is refreshed: its
    // compensated drift (nmi/h), verdict and "0.110 nmi/h, pass"; and a line
    // per verification for the tooltip. Empty without one.
    std::optional<double> verifiedDrift;
    bool verifiedPassed = false;
    QString verifiedText;
    QStringList verifiedLines;
  };
  // The rows of the next page of the list; sets atEnd_ at the last.
  QList<Row> readPage();

  const db::Archive* archive_ = nullptr;
  db::SessionFilter filter_;
  bool atEnd_ = true;  // the last page read was the archive's last
  QList<Row> rows_;
};

// Two parameter sets side by side, rows in the order of the paper's Table 4.
class ParameterComparisonModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Parameter, Unit, First, Second, Difference, Limit, ColumnCount };
  explicit ParameterComparisonModel(QObject* parent = nullptr);

  // Difference = second - first; beyond the limit when |difference| > the change limit.
  void setSets(const QString& firstName, const ImuErrors& first, const QString& secondName,
               const ImuErrors& second, const AcceptanceLimits& limits);
  void clear();
  bool hasSets() const { return has_; }
  int parameterAt(int row) const { return order_[static_cast<std::size_t>(row)]; }
  // Second minus first of parameter i (state order), user units.
  double differenceUser(int i) const;
  bool beyondLimit(int i) const;
  int beyondCount() const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  bool has_ = false;
  QString firstName_, secondName_;
  CalibVector first_ = CalibVector::Zero(), second_ = CalibVector::Zero();
  AcceptanceLimits limits_;
  std::vector<int> order_;
};

class ArchiveBrowser : public QWidget {
  Q_OBJECT

 public:
  ArchiveBrowser(DialogProvider* dialogs, QWidget* parent = nullptr);

  void setArchive(db::Archive* archive);
  SessionListModel* sessions() const { return model_; }
  QSortFilterProxyModel* proxy() const { return proxy_; }
  QTableView* table() const { return table_; }
  ParameterComparisonModel* comparison() const { return comparison_; }
  QLineEdit* textFilter() const { return text_; }
  // The archive's file or URL; editing it and pressing Open asks for another (archiveRequested).
  QLineEdit* archiveLocation() const { return location_; }
  UnitHistoryView* unitHistory() const { return history_; }
  FleetView* fleet() const { return fleet_; }
  QComboBox* unitFilter() const { return unit_; }

 public Q_SLOTS:
  void refresh();
  bool openSession(qint64 sessionId);
  bool compareSessions(qint64 first, qint64 second);
  bool deleteSession(qint64 sessionId);
  // The same on the table's selection.
  void openSelected();
  void compareSelected();
  void deleteSelected();
  // The history of the selected session's unit, in the Unit history tab.
  void showSelectedUnitHistory();

 Q_SIGNALS:
  void sessionOpened(const rinscal::ui::CalibrationOutcome& outcome);
  // The user asks for another archive: a file or postgresql://... URL.
  void archiveRequested(const QString& location);

 private:
  QList<qint64> selectedIds() const;

  DialogProvider* dialogs_;
  db::Archive* archive_ = nullptr;
  SessionListModel* model_ = nullptr;
  QSortFilterProxyModel* proxy_ = nullptr;
  QTableView* table_ = nullptr;
  ParameterComparisonModel* comparison_ = nullptr;
  QTableView* comparisonTable_ = nullptr;
  QLabel* comparisonLabel_ = nullptr;
  QLineEdit* location_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  UnitHistoryView* history_ = nullptr;
  FleetView* fleet_ = nullptr;
  QPushButton* historyButton_ = nullptr;
  QComboBox* unit_ = nullptr;
  QLineEdit* text_ = nullptr;
  QPushButton* open_ = nullptr;
  QPushButton* compare_ = nullptr;
  QPushButton* delete_ = nullptr;
};

}  // namespace rinscal::ui
