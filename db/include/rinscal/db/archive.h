#pragma once
// The session archive: units, calibration sessions, their parameter sets,
// acceptance results, verifications, convergence histories and an audit
// trail, in an SQLite file (a station's own, Qt's QSQLITE) or a PostgreSQL
// database (a lab's shared archive, QPSQL) with the same schema. The schema is
// migrated in numbered steps; every change of several rows is one transaction
// and writes its audit row in the same transaction, so a crash, a killed
// process or a lost server connection leaves each change whole or absent.
//
// An Archive is one database connection and, like every QSqlDatabase, must be
// used only in the thread that opened it; open one Archive per thread (WAL
// lets readers work while a writer commits; the server has row versions).

#include <QDateTime>
#include <QList>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "rinscal/io/document/params_json.h"
#include "rinscal/nav/thermal.h"

class QSqlError;
class QSqlQuery;

namespace rinscal::db {

struct Dialect;

// Where an archive is: an SQLite file name, or
// postgresql://USER@HOST:PORT/DBNAME[?host=/socket/dir&sslmode=MODE]
// (postgres:// too, as libpq takes). A password is never part of it: libpq
// finds it in PGPASSWORD or the password file (~/.pgpass, PGPASSFILE).
struct ArchiveLocation {
  bool server = false;
  QString file;  // SQLite
  // PostgreSQL; an empty host is libpq's default socket, port 0 its default.
  QString host, user, database, sslmode;
  int port = 0;
};
// The location named by text, or why it is refused (an unknown scheme, a URL
// that is not one, a password in it).
std::optional<ArchiveLocation> parseArchiveLocation(const QString& text, QString* why);

enum class SessionSource { Device, Log, Simulation };
enum class SessionState { Recording, Complete, Aborted, Failed };
enum class ParameterKind { Estimate, Reference, Truth, Imported };

// The words stored in the database ("device", "complete", "estimate", ...).
QString toString(SessionSource source);
QString toString(SessionState state);
QString toString(ParameterKind kind);

struct UnitRecord {
  qint64 id = 0;
  QString serial;
  QString model;
  QString notes;
};

// What a caller knows when a session starts.
struct NewSession {
  QString unitSerial;  // the unit is created when unknown
  QString operatorName;
  SessionSource source = SessionSource::Log;
  QString logPath;           // its SHA-256 is recorded when the file exists
  QString rotationPathJson;  // rinscal-path/1
  QString settingsJson;      // calibration settings; its SHA-256 is recorded too
  QString softwareVersion;
  QString softwareBuild;  // compiler and build type (softwareBuild())
  QString limitsJson;     // the limits the run is judged by; only its SHA-256 is recorded here
  QString stationJson;    // rinscal-station/1: the stand and its certificate; empty: none given
  QString notes;
  QDateTime startedUtc;  // now when not valid
};

struct SessionRecord {
  qint64 id = 0;    // this archive's; a session pushed to another gets another id there
  QString uid;      // 32 hex digits, the same in every archive the session is copied to
  QString station;  // the station (host name) that recorded it; empty for sessions before schema 5
  QString unitSerial;
  QString operatorName;
  QDateTime startedUtc;
  QDateTime endedUtc;  // not valid until the session is finished
  SessionSource source = SessionSource::Log;
  QString logPath;
  QString logSha256;  // lower-case hex, empty when the log was not readable
  QString rotationPathJson;
  QString settingsJson;
  SessionState state = SessionState::Recording;
  QString softwareVersion;
  QString notes;
  QString endReason;  // why it ended aborted or failed; empty otherwise
  // Of its log's samples; not known() when the log has no temperature, the
  // run did not finish, or the session is older than schema 6.
  SessionTemperature temperature;
  // The traceability of schema 8 (empty in older sessions): the stand
  // (rinscal-station/1), the build, and the SHA-256 (lower-case hex) of the
  // limits text and of settingsJson.
  QString stationJson;
  QString softwareBuild;
  QString limitsSha256;
  QString settingsSha256;
};

struct SessionFilter {
  QString unitSerial;  // exact serial; empty for every unit
  QString text;        // literal substring of operator, notes, unit serial or log path; empty for all
};

// Where a page of the session list ends: its last session, whose start time
// and id the next page continues after (listSessions' order).
struct SessionCursor {
  QDateTime startedUtc;
  qint64 id = 0;
};

struct ParameterSetRecord {
  qint64 id = 0;
  qint64 sessionId = 0;
  QString unitSerial;
  ParameterKind kind = ParameterKind::Estimate;
  QString paramsJson;  // rinscal-params/1, values and sigma
  QDateTime createdUtc;
  bool active = false;
  // The set itself; throws rinscal::ParamsError if the stored text is damaged.
  rinscal::ParameterSet parameters() const;
};

struct AcceptanceRecord {
  qint64 id = 0;
  qint64 sessionId = 0;
  QString limitsJson;
  bool passed = false;       // the overall verdict
  QString perParameterJson;  // verdict of each parameter
  QDateTime createdUtc;
};

// A verification by free navigation (rinscal --batch --verify), kept with
// the session whose parameter set it navigated with.
struct VerificationRecord {
  qint64 id = 0;
  qint64 sessionId = 0;
  QString logPath;
  QString logSha256;    // lower-case hex, empty when the log was not readable
  QString resultJson;   // rinscal-verify/1
  bool passed = false;  // against the drift limit, when there was one
  QDateTime createdUtc;
};

// A generic table of convergence history: rows x columns, row-major, e.g. a
// time column then estimates and sigmas. Stored as the blob of
// history_blob.h.
struct History {
  QStringList columns;
  std::vector<double> values;  // rows() * columns.size()
  int rows() const { return columns.isEmpty() ? 0 : static_cast<int>(values.size() / columns.size()); }
  bool operator==(const History& o) const { return columns == o.columns && values == o.values; }
};

struct AuditEntry {
  qint64 id = 0;
  QDateTime timeUtc;
  QString who;
  QString action;  // create, activate, finish, state, delete, migrate, ...
  QString object;  // e.g. "session 12", "parameter_set 4", "unit RINS-0042"
  QString details;
};

// Everything archived of one session, as --db-push copies it.
struct SessionBundle {
  SessionRecord session;
  QList<ParameterSetRecord> parameterSets;
  QList<AcceptanceRecord> acceptance;
  QList<VerificationRecord> verifications;
  std::optional<History> history;
};

class Archive {
 public:
  static constexpr int kSchemaVersion = 8;

  Archive();
  ~Archive();
  Archive(const Archive&) = delete;
  Archive& operator=(const Archive&) = delete;

  // QStandardPaths::AppDataLocation + "/archive.sqlite".
  static QString defaultPath();

  // Opens (creating when missing) and migrates the archive at location (a
  // file or a URL, ArchiveLocation); an empty string on success, else a
  // message naming it. A file that is not SQLite, fails PRAGMA quick_check or
  // has a newer schema is refused without being modified: both checks run on
  // a read-only connection before anything is written. A server database
  // with a newer schema is refused too.
  QString open(const QString& location = defaultPath());
  void close();
  bool isOpen() const;
  bool isServer() const { return dialect_ != nullptr && location_.server; }
  // The file or URL as opened.
  QString path() const { return path_; }
  // Where device sessions record when no file is named: "recordings" beside
  // the archive file, so the logs move, and are backed up, with it; for a
  // server archive, in this station's application data.
  QString recordingsFolder() const;
  // Why the last call failed; empty after a call that succeeded.
  QString lastError() const { return lastError_; }
  // Who the audit trail names; the login name by default.
  void setActor(const QString& who) { actor_ = who; }
  // The station new sessions are recorded by; the host name by default.
  void setStation(const QString& station) { station_ = station; }
  QString station() const { return station_; }

  int schemaVersion() const;
  // "ok", or what PRAGMA integrity_check found.
  QString integrityCheck() const;

  // The id of the unit with this serial, created with model and notes when unknown.
  std::optional<qint64> ensureUnit(const QString& serial, const QString& model = {},
                                   const QString& notes = {});
  QList<UnitRecord> units() const;

  std::optional<qint64> createSession(const NewSession& session);
  bool updateSessionState(qint64 sessionId, SessionState state);
  // Records the end time, the final state and why it ended (aborted or
  // failed; audited too), and re-hashes the log, now complete.
  bool finishSession(qint64 sessionId, SessionState state, const QString& reason = {});
  // The temperature of the session's log (CalibrationResult::temperature);
  // one that is not known() stores NULL. Audited.
  bool storeTemperature(qint64 sessionId, const SessionTemperature& temperature);
  std::optional<SessionRecord> session(qint64 sessionId) const;
  // Newest first (start time, then id).
  QList<SessionRecord> listSessions(const SessionFilter& filter = {}) const;
  // At most limit sessions of that order, those after `after` when given: a
  // page costs the same at the end of 100,000 sessions as at the start
  // (the next page continues from the cursor, not from an offset).
  QList<SessionRecord> listSessions(const SessionFilter& filter, const std::optional<SessionCursor>& after,
                                    int limit) const;
  // Deletes the session with its parameter sets, acceptance results and history.
  bool deleteSession(qint64 sessionId);
  std::optional<SessionBundle> bundle(qint64 sessionId) const;
  // Copies a session from another archive, with its times, uid and station,
  // in one transaction. The id it has here, and whether it was here already
  // (by uid: then nothing is written). A set active in the copy becomes the
  // unit's active set here unless the active set here is newer.
  struct Imported {
    qint64 id = 0;
    bool copied = false;
    bool activated = false;
  };
  std::optional<Imported> importSession(const SessionBundle& bundle);

  std::optional<qint64> addParameterSet(qint64 sessionId, ParameterKind kind,
                                        const rinscal::ParameterSet& set, bool activate = false);
  // Makes the set the unit's active one and deactivates the unit's others, in one transaction.
  bool activateParameterSet(qint64 parameterSetId);
  std::optional<ParameterSetRecord> activeParameterSet(const QString& unitSerial) const;
  QList<ParameterSetRecord> parameterSets(qint64 sessionId) const;
  // Those of several sessions, by session, then id (as acceptanceResults).
  QList<ParameterSetRecord> parameterSets(const QList<qint64>& sessionIds) const;

  std::optional<qint64> storeAcceptance(qint64 sessionId, const QString& limitsJson, bool passed,
                                        const QString& perParameterJson);
  QList<AcceptanceRecord> acceptanceResults(qint64 sessionId) const;
  // Those of several sessions in one query per 500 ids (a page of the
  // session list), by session, then id.
  QList<AcceptanceRecord> acceptanceResults(const QList<qint64>& sessionIds) const;

  std::optional<qint64> storeVerification(qint64 sessionId, const QString& logPath, bool passed,
                                          const QString& resultJson);
  QList<VerificationRecord> verifications(qint64 sessionId) const;
  QList<VerificationRecord> verifications(const QList<qint64>& sessionIds) const;

  // One history per session; storing again replaces it.
  bool storeHistory(qint64 sessionId, const History& history);
  std::optional<History> loadHistory(qint64 sessionId) const;

  // Newest first, at most `limit` entries.
  QList<AuditEntry> audit(int limit = 1000) const;

 private:
  class Transaction;
  QString openFile(const QString& path);
  QString openServer(const ArchiveLocation& location);
  bool fail(const QString& message) const;
  // Why a statement failed: a lock that outlasted the wait and a lost server
  // connection in words of their own, else context and the driver's text.
  bool failWith(const QSqlError& error, const QString& context) const;
  bool exec(QSqlQuery& query) const;
  // One row of a verdict table (acceptance_results, verifications): the
  // session, the text columns, the verdict and the time, with its audit row.
  // The row alone, inside the caller's transaction.
  std::optional<qint64> insertVerdictRow(const char* table, qint64 sessionId, const QStringList& textColumns,
                                         const QStringList& texts, bool passed, const QDateTime& createdUtc);
  std::optional<qint64> insertVerdict(const char* table, const char* object, qint64 sessionId,
                                      const QStringList& textColumns, const QStringList& texts, bool passed);
  // These run inside the caller's transaction.
  bool addAudit(const QString& action, const QString& object, const QString& details);
  std::optional<qint64> unitId(const QString& serial, const QString& model, const QString& notes);
  // Locks the unit of the set (a server: concurrent activations of one unit
  // wait for each other) and makes the set its active one.
  bool activateInTransaction(qint64 parameterSetId);
  QString migrate();

  const Dialect* dialect_ = nullptr;  // null while closed
  ArchiveLocation location_;
  QString connection_;
  QString path_;
  QString actor_;
  QString station_;
  mutable QString lastError_;
};

}  // namespace rinscal::db
