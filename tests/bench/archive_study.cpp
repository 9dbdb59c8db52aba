// The archive at scale: an SQLite file and a private PostgreSQL server
// (tests/db/pg_cluster.sh: initdb into a temporary folder, a Unix socket of
// its own; stopped at the end) filled with N synthetic finished sessions
// across 50 units and 5 stations. Every session has what a calibration
// archives: an estimate with sigma (rinscal-params/1), its acceptance
// (rinscal-acceptance/1 against the default limits), a verification
// (rinscal-verify/1), its temperature, a convergence history and the audit
// rows the write path makes. Unit RINS-0000 has 500 sessions at every N.
//
// The schema is the db code's (Archive::open creates it). The first 200
// sessions go through the write path (Archive's calls, a transaction each),
// whose time per session is reported; the rest are prepared inserts into the
// same tables, 5,000 sessions per transaction.
//
// Measured, "after" through the code the program runs: the ArchiveBrowser
// widget offscreen (setArchive until its first rows, a scroll to the end of
// what it has read, the unit filter), Archive::listSessions of one unit
// (--list-sessions --unit), loadUnitHistory of the 500-session unit
// (--unit-history), loadFleet (--fleet; every unit found on the first pages,
// and with a unit of no session added, which reads every page), pushSessions of a station file of 1,000 new
// sessions
// (--db-push), and the bytes per session. "Before": the statements of schema
// 6 as released, on the schema-6 indexes, in a transaction rolled back at
// the end (both databases undo DDL), so the archive is the same for both.
// The browser of schema 6 read every session with two queries each; that
// is timed over the first 200 rows and scaled to N, as is said where printed.
//
// The synthetic histories have 20 points; a real one of the default
// 30-minute session has one point a second for each pass (history_interval_s),
// thousands of points, and its blob size dominates the file: the bytes are
// printed apart so a reader can scale them.

#include "archive_study.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QScrollBar>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTableView>
#include <QTemporaryDir>
#include <QUrl>
#include <QUuid>
#include <chrono>
#include <cstdio>
#include <random>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/archive_push.h"
#include "rinscal/db/calibration_history.h"
#include "rinscal/db/fleet.h"
#include "rinscal/db/history_blob.h"
#include "rinscal/db/unit_history.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/ui/archive/archive_browser.h"
#include "rinscal/ui/window/dialog_provider.h"
#include "rinscal/verification/verifier.h"

namespace rinscal {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

constexpr int kUnits = 50, kStations = 5, kBusyUnitSessions = 500;
constexpr int kApiSessions = 200, kPushSessions = 1000, kHistoryPoints = 20, kBatch = 5000;
const QString kBusyUnit = QStringLiteral("RINS-0000");

QString unitSerial(int u) { return QStringLiteral("RINS-%1").arg(u, 4, 10, QLatin1Char('0')); }
QString stationOf(int i) { return QStringLiteral("station-%1").arg(i % kStations); }
// Every (n / 500)-th session is RINS-0000's; the others go round the 49 other units.
int unitOf(int i, int n) { return i % (n / kBusyUnitSessions) == 0 ? 0 : 1 + i % (kUnits - 1); }
// Five years of sessions, evenly spaced, oldest first.
QDateTime startOf(int i, int n) {
  const qint64 span_s = 5LL * 365 * 86400;
  return QDateTime(QDate(2021, 1, 1), QTime(0, 0), Qt::UTC).addSecs(span_s * i / n);
}
QString iso(const QDateTime& t) { return t.toUTC().toString(Qt::ISODateWithMs); }

// What every session stores alike, made once; estimates and verdicts are per session.
struct Content {
  QString path = QString::fromStdString(path_to_json(table2_path()));
  QString settings = QStringLiteral(
      "{\"format\":\"rinscal-settings/1\",\"rounds\":3,\"history_interval_s\":1,\"identify_noise\":true}");
  QString limits = QString::fromStdString(default_limits_json());
  QString verification;
  std::vector<QByteArray> histories;
  CalibVector sigma;
  std::mt19937_64 rng{29};
  std::normal_distribution<double> gauss;

  Content() {
    Verification v;
    v.compensated.ok = true;
    v.compensated.summary.drift_m_s = 0.05;
    verification = QString::fromStdString(verification_to_json(v, "session", DriftVerdict{}));
    for (int p = 0; p < kNumCalibParams; ++p) sigma[p] = 1.5 * calib_param_units()[p].si_per_unit;
    for (int k = 0; k < 8; ++k) {
      std::vector<HistoryPoint> points(kHistoryPoints);
      for (int j = 0; j < kHistoryPoints; ++j) {
        points[j].t_s = 90.0 * j;
        points[j].pass = j * 3 / kHistoryPoints;
        for (int s = 0; s < kNumStates; ++s) {
          points[j].estimate[s] = 1e-5 * gauss(rng);
          points[j].sigma[s] = 1e-4 / (1.0 + j) * (1.0 + 0.1 * gauss(rng));
        }
      }
      histories.push_back(db::encodeHistory(db::historyTable(points)));
    }
  }
  ParameterSet estimate() {
    CalibVector x;
    for (int p = 0; p < kNumCalibParams; ++p) x[p] = 10.0 * sigma[p] + sigma[p] * gauss(rng);
    return {ImuErrors::from_vector(x), ImuErrors::from_vector(sigma)};
  }
  // One acceptance in fifty fails, as a change limit would.
  static bool passes(int i) { return i % 50 != 7; }
};

// A connection of the bench's own to the archive, for the bulk fill and the
// schema-6 statements.
class Raw {
 public:
  explicit Raw(const QString& location) {
    QString why;
    const auto l = db::parseArchiveLocation(location, &why);
    QSqlDatabase d = QSqlDatabase::addDatabase(l->server ? "QPSQL" : "QSQLITE", name_);
    server_ = l->server;
    if (l->server) {
      d.setHostName(l->host);
      d.setPort(l->port);
      d.setUserName(l->user);
      d.setDatabaseName(l->database);
    } else {
      d.setDatabaseName(location);
    }
    if (!d.open()) std::fprintf(stderr, "cannot open %s\n", qPrintable(location));
  }
  ~Raw() {
    QSqlDatabase::database(name_, false).close();
    QSqlDatabase::removeDatabase(name_);
  }
  QSqlDatabase db() const { return QSqlDatabase::database(name_, false); }
  bool server() const { return server_; }
  void exec(const QString& sql) {
    QSqlQuery q(db());
    if (!q.exec(sql)) std::fprintf(stderr, "%s: %s\n", qPrintable(sql), qPrintable(q.lastError().text()));
  }
  QVariant scalar(const QString& sql) {
    QSqlQuery q(db());
    if (!q.exec(sql) || !q.next()) return {};
    return q.value(0);
  }

 private:
  static inline int count_ = 0;
  QString name_ = QStringLiteral("bench-raw-%1").arg(++count_);
  bool server_ = false;
};

// A session through the write path, as a calibration run archives it.
bool writeThroughApi(db::Archive& a, Content& c, int i, int n) {
  db::NewSession s;
  s.unitSerial = unitSerial(unitOf(i, n));
  s.operatorName = QStringLiteral("op-%1").arg(i % 7);
  s.source = db::SessionSource::Log;
  s.logPath = QStringLiteral("/data/logs/session-%1.rlog").arg(i);
  s.rotationPathJson = c.path;
  s.settingsJson = c.settings;
  s.softwareVersion = QStringLiteral("1.4.0");
  s.startedUtc = startOf(i, n);
  a.setStation(stationOf(i));
  const std::optional<qint64> id = a.createSession(s);
  if (!id) return false;
  const ParameterSet set = c.estimate();
  const AcceptanceResult verdict = evaluate_acceptance(default_limits(), set, std::nullopt);
  SessionTemperature t;
  t.samples = 1800;
  t.mean_c = 25.0 + i % 11;
  t.min_c = t.mean_c - 0.4;
  t.max_c = t.mean_c + 0.5;
  t.rate_c_per_h = 0.3;
  db::History h = *db::decodeHistory(c.histories[static_cast<std::size_t>(i) % c.histories.size()]);
  return a.storeTemperature(*id, t) && a.addParameterSet(*id, db::ParameterKind::Estimate, set, true) &&
         a.storeAcceptance(*id, c.limits, Content::passes(i),
                           QString::fromStdString(acceptance_to_json(verdict, "default", NoiseReport{}))) &&
         a.storeVerification(*id, s.logPath, true, c.verification) && a.storeHistory(*id, h) &&
         a.finishSession(*id, db::SessionState::Complete);
}

// Sessions first..n-1 as prepared inserts into the schema Archive made, with
// the audit rows the write path writes; ids continue after the write path's.
bool bulkFill(Raw& raw, Content& c, int first, int n, const QList<db::UnitRecord>& units) {
  QSqlDatabase d = raw.db();
  const qint64 base = raw.scalar(QStringLiteral("SELECT MAX(id) FROM sessions")).toLongLong();
  const qint64 setBase =
      raw.scalar(QStringLiteral("SELECT COALESCE(MAX(id), 0) FROM parameter_sets")).toLongLong();
  const qint64 accBase =
      raw.scalar(QStringLiteral("SELECT COALESCE(MAX(id), 0) FROM acceptance_results")).toLongLong();
  const qint64 verBase =
      raw.scalar(QStringLiteral("SELECT COALESCE(MAX(id), 0) FROM verifications")).toLongLong();
  QHash<QString, qint64> unitIds;
  for (const db::UnitRecord& u : units) unitIds.insert(u.serial, u.id);
  QSqlQuery session(d), set(d), acc(d), ver(d), hist(d), audit(d);
  session.prepare(QStringLiteral(
      "INSERT INTO sessions (id, unit_id, operator, started_utc, ended_utc, source, log_path, log_sha256,"
      " path_json, settings_json, state, software_version, notes, end_reason, uid, station,"
      " temperature_samples, temperature_mean_c, temperature_min_c, temperature_max_c,"
      " temperature_rate_c_per_h) VALUES (?, ?, ?, ?, ?, 'log', ?, ?, ?, ?, 'complete', '1.4.0', '', '',"
      " ?, ?, 1800, ?, ?, ?, 0.3)"));
  set.prepare(QStringLiteral(
      "INSERT INTO parameter_sets (id, session_id, unit_id, kind, params_json, created_utc, active)"
      " VALUES (?, ?, ?, 'estimate', ?, ?, 0)"));
  acc.prepare(QStringLiteral(
      "INSERT INTO acceptance_results (id, session_id, limits_json, verdict, parameters_json, created_utc)"
      " VALUES (?, ?, ?, ?, ?, ?)"));
  ver.prepare(QStringLiteral(
      "INSERT INTO verifications (id, session_id, log_path, log_sha256, result_json, verdict, created_utc)"
      " VALUES (?, ?, ?, ?, ?, 'pass', ?)"));
  hist.prepare(QStringLiteral("INSERT INTO convergence_history (session_id, data, points) VALUES (?, ?, ?)"));
  audit.prepare(QStringLiteral(
      "INSERT INTO audit (time_utc, who, action, object, details) VALUES (?, 'bench', ?, ?, ?)"));
  const auto run = [](QSqlQuery& q) {
    if (q.exec()) return true;
    std::fprintf(stderr, "bulk insert: %s\n", qPrintable(q.lastError().text()));
    return false;
  };
  const QString sha = QStringLiteral("0123456789abcdef").repeated(4);
  for (int i = first; i < n;) {
    if (!d.transaction()) return false;
    for (const int end = std::min(n, i + kBatch); i < end; ++i) {
      const qint64 id = base + (i - first) + 1;
      const QDateTime started = startOf(i, n), ended = started.addSecs(2400);
      const QString unit = unitSerial(unitOf(i, n));
      const QString log = QStringLiteral("/data/logs/session-%1.rlog").arg(i);
      const double mean = 25.0 + i % 11;
      for (const QVariant& v :
           {QVariant(id), QVariant(unitIds.value(unit)), QVariant(QStringLiteral("op-%1").arg(i % 7)),
            QVariant(iso(started)), QVariant(iso(ended)), QVariant(log), QVariant(sha), QVariant(c.path),
            QVariant(c.settings), QVariant(QUuid::createUuid().toString(QUuid::Id128)),
            QVariant(stationOf(i)), QVariant(mean), QVariant(mean - 0.4), QVariant(mean + 0.5)})
        session.addBindValue(v);
      const ParameterSet estimate = c.estimate();
      const AcceptanceResult verdict = evaluate_acceptance(default_limits(), estimate, std::nullopt);
      for (const QVariant& v :
           {QVariant(setBase + (i - first) + 1), QVariant(id), QVariant(unitIds.value(unit)),
            QVariant(QString::fromStdString(params_to_json(estimate))), QVariant(iso(ended))})
        set.addBindValue(v);
      for (const QVariant& v :
           {QVariant(accBase + (i - first) + 1), QVariant(id), QVariant(c.limits),
            QVariant(Content::passes(i) ? QStringLiteral("pass") : QStringLiteral("fail")),
            QVariant(QString::fromStdString(acceptance_to_json(verdict, "default", NoiseReport{}))),
            QVariant(iso(ended))})
        acc.addBindValue(v);
      for (const QVariant& v : {QVariant(verBase + (i - first) + 1), QVariant(id), QVariant(log),
                                QVariant(sha), QVariant(c.verification), QVariant(iso(ended))})
        ver.addBindValue(v);
      hist.addBindValue(id);
      hist.addBindValue(c.histories[static_cast<std::size_t>(i) % c.histories.size()]);
      hist.addBindValue(kHistoryPoints);
      if (!run(session) || !run(set) || !run(acc) || !run(ver) || !run(hist)) return false;
      const QString object = QStringLiteral("session %1").arg(id);
      for (const char* action : {"create", "temperature", "create", "create", "create", "create", "finish"}) {
        audit.addBindValue(iso(ended));
        audit.addBindValue(QString::fromLatin1(action));
        audit.addBindValue(object);
        audit.addBindValue(QStringLiteral("unit %1").arg(unit));
        if (!run(audit)) return false;
      }
    }
    if (!d.commit()) return false;
  }
  if (raw.server()) {
    // Explicit ids leave the serial sequences behind: the next write path id follows the last.
    for (const char* table : {"sessions", "parameter_sets", "acceptance_results", "verifications", "audit"})
      raw.exec(QStringLiteral("SELECT setval(pg_get_serial_sequence('%1', 'id'), (SELECT MAX(id) FROM %1))")
                   .arg(QLatin1String(table)));
  }
  // Each unit's newest estimate is its active set, as the write path leaves it.
  raw.exec(QStringLiteral("UPDATE parameter_sets SET active = 0 WHERE active = 1"));
  raw.exec(
      QStringLiteral("UPDATE parameter_sets SET active = 1 WHERE id IN (SELECT MAX(id) FROM parameter_sets "
                     "GROUP BY unit_id)"));
  return true;
}

// The schema-6 statements as released (records.cpp before schema 7).
const char* const kOldColumns =
    "s.id, u.serial, s.operator, s.started_utc, s.ended_utc, s.source, s.log_path, s.log_sha256, s.path_json,"
    " s.settings_json, s.state, s.software_version, s.notes, s.end_reason, s.uid, s.station,"
    " s.temperature_samples, s.temperature_mean_c, s.temperature_min_c, s.temperature_max_c,"
    " s.temperature_rate_c_per_h FROM sessions s JOIN units u ON u.id = s.unit_id";

QList<qint64> oldListSessions(Raw& raw, const QString& unit) {
  QSqlQuery q(raw.db());
  q.prepare(QStringLiteral("SELECT ") + QLatin1String(kOldColumns) +
            QStringLiteral(" WHERE (? = '' OR u.serial = ?) AND (? = '' OR s.operator %1 ? ESCAPE '\\'"
                           " OR s.notes %1 ? ESCAPE '\\' OR u.serial %1 ? ESCAPE '\\'"
                           " OR s.log_path %1 ? ESCAPE '\\' OR s.station %1 ? ESCAPE '\\')"
                           " ORDER BY s.started_utc DESC, s.id DESC")
                .arg(raw.server() ? QStringLiteral("ILIKE") : QStringLiteral("LIKE")));
  // Bound as records.cpp's bind() did: a null string as "", not NULL.
  const QString u = unit.isNull() ? QStringLiteral("") : unit, any = QStringLiteral("%%");
  for (const QString& v : {u, u, QStringLiteral(""), any, any, any, any, any}) q.addBindValue(v);
  QList<qint64> ids;
  if (!q.exec()) std::fprintf(stderr, "old list: %s\n", qPrintable(q.lastError().text()));
  while (q.next()) {
    ids << q.value(0).toLongLong();
    for (int c = 1; c < 21; ++c) q.value(c);  // every column read, as sessionFrom did
  }
  return ids;
}

// One session's verdicts as schema 6's browser and unit history read them: a query each.
int oldPerSession(Raw& raw, qint64 id, bool withSets) {
  int rows = 0;
  QSqlQuery q(raw.db());
  QStringList statements = {
      QStringLiteral("SELECT id, session_id, log_path, log_sha256, result_json, verdict, created_utc"
                     " FROM verifications WHERE session_id = ? ORDER BY id"),
      QStringLiteral("SELECT id, session_id, limits_json, verdict, parameters_json, created_utc"
                     " FROM acceptance_results WHERE session_id = ? ORDER BY id")};
  if (withSets)
    statements << QStringLiteral(
        "SELECT p.id, p.session_id, u.serial, p.kind, p.params_json, p.created_utc, p.active FROM"
        " parameter_sets p JOIN units u ON u.id = p.unit_id WHERE p.session_id = ? ORDER BY p.id");
  for (int k = 0; k < statements.size(); ++k) {
    q.prepare(statements[k]);
    q.addBindValue(id);
    q.exec();
    while (q.next()) {
      ++rows;
      if (k == 2) params_from_json(q.value(4).toString().toStdString());  // as loadUnitHistory parses it
    }
  }
  return rows;
}

struct Figures {
  double apiMsPerSession = 0, fillS = 0;
  double openMs = 0, scrollMs = 0, unitFilterMs = 0, listUnitMs = 0, historyMs = 0, pushS = 0;
  int firstRows = 0, rowsAfterScroll = 0, unitRows = 0, historySessions = 0, pushed = 0;
  double fleetMs = 0, fleetAllPagesMs = 0;
  int fleetUnits = 0;
  double oldOpenMs = 0, oldUnitFilterMs = 0, oldListUnitMs = 0, oldHistoryMs = 0;
  double bytesPerSession = 0, historyBytesPerSession = 0;
};

// The browser over the archive: setArchive until the first rows are shown.
void measureBrowser(db::Archive& a, Figures& f) {
  ui::QueuedDialogProvider dialogs;
  ui::ArchiveBrowser browser(&dialogs);
  browser.resize(1000, 700);
  browser.show();
  QApplication::processEvents();
  auto t0 = Clock::now();
  browser.setArchive(&a);
  QApplication::processEvents();
  f.openMs = ms_since(t0);
  f.firstRows = browser.sessions()->rowCount();
  // A scroll to the last row read asks the model for the next page.
  t0 = Clock::now();
  browser.table()->scrollToBottom();
  QApplication::processEvents();
  f.scrollMs = ms_since(t0);
  f.rowsAfterScroll = browser.sessions()->rowCount();
  QComboBox* unit = browser.unitFilter();
  t0 = Clock::now();
  unit->setCurrentIndex(unit->findData(kBusyUnit));
  browser.refresh();
  QApplication::processEvents();
  f.unitFilterMs = ms_since(t0);
}

void measureBefore(Raw& raw, int n, Figures& f) {
  raw.db().transaction();
  for (const char* sql :
       {"DROP INDEX sessions_by_time", "DROP INDEX acceptance_results_by_session",
        "DROP INDEX sessions_by_unit", "CREATE INDEX sessions_by_unit ON sessions(unit_id, started_utc)"})
    raw.exec(QString::fromLatin1(sql));
  // The browser: every session, then two queries per session.
  auto t0 = Clock::now();
  const QList<qint64> all = oldListSessions(raw, {});
  const double listMs = ms_since(t0);
  t0 = Clock::now();
  const int sampled = std::min<int>(200, static_cast<int>(all.size()));
  for (int i = 0; i < sampled; ++i) oldPerSession(raw, all[i], false);
  f.oldOpenMs = listMs + ms_since(t0) / sampled * n;
  t0 = Clock::now();
  const QList<qint64> unit = oldListSessions(raw, kBusyUnit);
  f.oldListUnitMs = ms_since(t0);
  t0 = Clock::now();
  for (const qint64 id : unit) oldPerSession(raw, id, false);
  f.oldUnitFilterMs = f.oldListUnitMs + ms_since(t0);
  // --unit-history: the unit's sessions, then sets and verdicts per session.
  t0 = Clock::now();
  for (const qint64 id : oldListSessions(raw, kBusyUnit)) oldPerSession(raw, id, true);
  f.oldHistoryMs = ms_since(t0);
  raw.db().rollback();
}

Figures measure(const QString& location, int n, const QString& scratch) {
  Figures f;
  Content c;
  db::Archive a;
  if (const QString e = a.open(location); !e.isEmpty()) {
    std::fprintf(stderr, "%s\n", qPrintable(e));
    return f;
  }
  auto t0 = Clock::now();
  for (int i = 0; i < kApiSessions; ++i)
    if (!writeThroughApi(a, c, i, n)) std::fprintf(stderr, "write path: %s\n", qPrintable(a.lastError()));
  f.apiMsPerSession = ms_since(t0) / kApiSessions;
  for (int u = 0; u < kUnits; ++u) a.ensureUnit(unitSerial(u));
  {
    Raw raw(location);
    t0 = Clock::now();
    bulkFill(raw, c, kApiSessions, n, a.units());
    if (raw.server()) raw.exec(QStringLiteral("ANALYZE"));  // autovacuum would, minutes later
    f.fillS = ms_since(t0) / 1000.0;
    measureBefore(raw, n, f);
  }
  measureBrowser(a, f);
  t0 = Clock::now();
  f.unitRows = static_cast<int>(a.listSessions({kBusyUnit, {}}).size());
  f.listUnitMs = ms_since(t0);
  t0 = Clock::now();
  QString why;
  const auto h = db::loadUnitHistory(a, kBusyUnit, &why);
  f.historyMs = ms_since(t0);
  f.historySessions = h ? static_cast<int>(h->sessions.size()) : -1;
  t0 = Clock::now();
  const auto fleet = db::loadFleet(a, std::nullopt, &why);
  f.fleetMs = ms_since(t0);
  f.fleetUnits = fleet ? static_cast<int>(fleet->units.size()) : -1;
  a.ensureUnit(QStringLiteral("RINS-NONE"));  // never found: the fleet reads every page
  t0 = Clock::now();
  db::loadFleet(a, std::nullopt, &why);
  f.fleetAllPagesMs = ms_since(t0);
  {
    Raw raw(location);
    if (raw.server()) {
      f.bytesPerSession =
          raw.scalar(QStringLiteral("SELECT pg_database_size(current_database())")).toDouble() / n;
      f.historyBytesPerSession =
          raw.scalar(QStringLiteral("SELECT pg_total_relation_size('convergence_history')")).toDouble() / n;
    } else {
      raw.exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
      f.bytesPerSession = static_cast<double>(QFileInfo(location).size()) / n;
      f.historyBytesPerSession =
          raw.scalar(QStringLiteral("SELECT SUM(length(data)) FROM convergence_history")).toDouble() / n;
    }
  }
  // --db-push: a station's file of 1,000 new sessions into the archive.
  // A new file per archive measured: each push copies exactly these 1,000.
  const QString station =
      scratch +
      QStringLiteral("/station-%1-%2.sqlite").arg(QLatin1String(a.isServer() ? "pg" : "file")).arg(n);
  QFile::remove(station);
  {
    db::Archive s;
    s.open(station);
    for (int i = 0; i < kPushSessions; ++i) writeThroughApi(s, c, n + i, n + kPushSessions);
  }
  db::Archive from;
  from.open(station);
  t0 = Clock::now();
  const db::PushReport r = db::pushSessions(from, a);
  f.pushS = ms_since(t0) / 1000.0;
  f.pushed = static_cast<int>(r.copied.size());
  if (!r.error.isEmpty()) std::fprintf(stderr, "push: %s\n", qPrintable(r.error));
  return f;
}

void print(const char* backend, int n, const Figures& f) {
  std::printf("\n%s, %d sessions (50 units, 5 stations; %s has %d):\n", backend, n, qPrintable(kBusyUnit),
              kBusyUnitSessions);
  std::printf("  write path (Archive calls, 7 transactions a session): %.2f ms/session (%.0f s for %d)\n",
              f.apiMsPerSession, f.apiMsPerSession * n / 1000.0, n);
  std::printf("  bulk fill of the rest (prepared inserts, %d sessions a transaction): %.1f s\n", kBatch,
              f.fillS);
  std::printf("  %-44s %12s %12s\n", "", "schema 6", "schema 7");
  std::printf("  %-44s %9.0f ms* %9.1f ms   (%d rows; schema 6 read all %d)\n", "archive browser, first rows",
              f.oldOpenMs, f.openMs, f.firstRows, n);
  std::printf("  %-44s %12s %9.1f ms   (%d rows read by then)\n", "  scroll to the end: next page", "-",
              f.scrollMs, f.rowsAfterScroll);
  std::printf("  %-44s %9.1f ms  %9.1f ms\n", "  filter by unit (500 sessions)", f.oldUnitFilterMs,
              f.unitFilterMs);
  std::printf("  %-44s %9.1f ms  %9.1f ms   (%d rows)\n", "--list-sessions --unit (the query)",
              f.oldListUnitMs, f.listUnitMs, f.unitRows);
  std::printf("  %-44s %9.1f ms  %9.1f ms   (%d sessions)\n", "--unit-history (500 sessions)", f.oldHistoryMs,
              f.historyMs, f.historySessions);
  std::printf("  %-44s %12s %9.1f ms   (%d units, each found on the first pages)\n", "--fleet", "-",
              f.fleetMs, f.fleetUnits);
  std::printf("  %-44s %12s %9.1f ms   (a unit without a session: all %d pages of 500)\n",
              "--fleet, every page read", "-", f.fleetAllPagesMs, (n + 499) / 500);
  std::printf("  %-44s %12s %9.1f s    (%d copied, %.2f ms each)\n", "--db-push of 1,000 new sessions", "-",
              f.pushS, f.pushed, f.pushS * 1000.0 / std::max(1, f.pushed));
  std::printf("  %-44s %12s %9.0f B    (history blobs of %d points: %.0f B of it)\n", "size per session", "-",
              f.bytesPerSession, kHistoryPoints, f.historyBytesPerSession);
  std::printf(
      "  * schema 6's browser: every session listed, plus two queries per session timed over 200 and"
      " scaled to %d\n",
      n);
  std::fflush(stdout);
}

}  // namespace
}  // namespace rinscal

int archive_study(const std::vector<int>& sizes, bool sqlite, bool postgresql) {
  using namespace rinscal;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  int argc = 1;
  char name[] = "rinscal-bench";
  char* argv[] = {name, nullptr};
  QApplication app(argc, argv);
  QTemporaryDir scratch(QDir::tempPath() + QStringLiteral("/rinscal-archive-bench-XXXXXX"));
  if (!scratch.isValid()) return 1;
  std::printf("rinscal-bench archive: %s\n", qPrintable(scratch.path()));
  if (sqlite)
    for (const int n : sizes) {
      const QString file = scratch.filePath(QStringLiteral("archive-%1.sqlite").arg(n));
      print("SQLite file", n, measure(file, n, scratch.path()));
      QFile::remove(file);
    }
  if (postgresql) {
    // A Unix socket path is at most 107 bytes: the cluster's folder is short.
    const QString dir = QStringLiteral("/tmp/rinscal-bench-pg-%1").arg(QCoreApplication::applicationPid());
    QProcess start;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("RINSCAL_PG_FSYNC"),
               QStringLiteral("on"));  // the test cluster's default is off
    start.setProcessEnvironment(env);
    start.start(QStringLiteral("bash"), {QStringLiteral(RINSCAL_PG_CLUSTER), QStringLiteral("start"), dir});
    start.waitForFinished(120000);
    const QString server = QString::fromUtf8(start.readAllStandardOutput()).trimmed();
    if (start.exitCode() != 0 || server.isEmpty()) {
      std::fprintf(stderr, "cannot start PostgreSQL: %s\n", start.readAllStandardError().constData());
      return 1;
    }
    {
      Raw admin(server);
      std::printf("PostgreSQL %s at %s (fsync %s)\n",
                  qPrintable(admin.scalar(QStringLiteral("SHOW server_version")).toString()), qPrintable(dir),
                  qPrintable(admin.scalar(QStringLiteral("SHOW fsync")).toString()));
    }
    for (const int n : sizes) {
      QUrl url(server);
      url.setPath(QStringLiteral("/bench_%1").arg(n));
      {
        Raw admin(server);
        admin.exec(QStringLiteral("DROP DATABASE IF EXISTS bench_%1").arg(n));
        admin.exec(QStringLiteral("CREATE DATABASE bench_%1").arg(n));
      }
      print("PostgreSQL", n, measure(url.toString(), n, scratch.path()));
    }
    QProcess::execute(QStringLiteral("bash"),
                      {QStringLiteral(RINSCAL_PG_CLUSTER), QStringLiteral("stop"), dir});
    QDir(dir).removeRecursively();
  }
  return 0;
}
