// The archive's schema: the numbered migration steps and the migration
// that brings an archive up to kSchemaVersion.

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>

#include "dialect.h"
#include "rinscal/db/archive.h"
#include "transaction.h"

namespace rinscal::db {
namespace {

// Each step moves the schema from version i to i + 1 (index i); append, never
// edit. The tokens in braces are the dialect's (Dialect::expand): for SQLite
// they give the statements as released.
const QList<QStringList>& migrations() {
  static const QList<QStringList> steps = {
      // 1: base tables.
      {QStringLiteral("CREATE TABLE units ("
                      " id {id},"
                      " serial TEXT NOT NULL UNIQUE,"
                      " model TEXT NOT NULL DEFAULT '',"
                      " notes TEXT NOT NULL DEFAULT '')"),
       QStringLiteral("CREATE TABLE sessions ("
                      " id {id},"
                      " unit_id INTEGER NOT NULL REFERENCES units(id),"
                      " operator TEXT NOT NULL,"
                      " started_utc TEXT NOT NULL,"
                      " ended_utc TEXT,"
                      " source TEXT NOT NULL CHECK (source IN ('device', 'log', 'simulation')),"
                      " log_path TEXT NOT NULL DEFAULT '',"
                      " log_sha256 TEXT NOT NULL DEFAULT '',"
                      " path_json TEXT NOT NULL DEFAULT '',"
                      " settings_json TEXT NOT NULL DEFAULT '',"
                      " state TEXT NOT NULL CHECK (state IN ('recording', 'complete', 'aborted', 'failed')),"
                      " software_version TEXT NOT NULL DEFAULT '',"
                      " notes TEXT NOT NULL DEFAULT '')"),
       QStringLiteral("CREATE TABLE parameter_sets ("
                      " id {id},"
                      " session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,"
                      " kind TEXT NOT NULL CHECK (kind IN ('estimate', 'reference', 'truth', 'imported')),"
                      " params_json TEXT NOT NULL,"
                      " created_utc TEXT NOT NULL,"
                      " active INTEGER NOT NULL DEFAULT 0 CHECK (active IN (0, 1)))"),
       QStringLiteral("CREATE TABLE acceptance_results ("
                      " id {id},"
                      " session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,"
                      " limits_json TEXT NOT NULL,"
                      " verdict TEXT NOT NULL CHECK (verdict IN ('pass', 'fail')),"
                      " parameters_json TEXT NOT NULL,"
                      " created_utc TEXT NOT NULL)"),
       QStringLiteral("CREATE TABLE convergence_history ("
                      " session_id INTEGER PRIMARY KEY REFERENCES sessions(id) ON DELETE CASCADE,"
                      " data {blob} NOT NULL,"
                      " points INTEGER NOT NULL)")},
      // 2: the audit trail, and "one active parameter set per unit" enforced by
      // the database: parameter sets get their unit (filled from the session),
      // duplicates left by version 1 keep only the newest active, and a partial
      // unique index forbids two. Plus the index the archive browser sorts by.
      {QStringLiteral("CREATE TABLE audit ("
                      " id {id},"
                      " time_utc TEXT NOT NULL,"
                      " who TEXT NOT NULL,"
                      " action TEXT NOT NULL,"
                      " object TEXT NOT NULL,"
                      " details TEXT NOT NULL DEFAULT '')"),
       QStringLiteral("ALTER TABLE parameter_sets ADD COLUMN unit_id INTEGER REFERENCES units(id)"),
       QStringLiteral("UPDATE parameter_sets SET unit_id ="
                      " (SELECT unit_id FROM sessions WHERE sessions.id = parameter_sets.session_id)"),
       QStringLiteral("UPDATE parameter_sets SET active = 0 WHERE active = 1 AND id NOT IN"
                      " (SELECT MAX(id) FROM parameter_sets WHERE active = 1 GROUP BY unit_id)"),
       QStringLiteral(
           "CREATE UNIQUE INDEX parameter_sets_one_active ON parameter_sets(unit_id) WHERE active = 1"),
       QStringLiteral("CREATE INDEX parameter_sets_by_session ON parameter_sets(session_id)"),
       QStringLiteral("CREATE INDEX sessions_by_unit ON sessions(unit_id, started_utc)"),
       QStringLiteral("INSERT INTO audit (time_utc, who, action, object, details)"
                      " VALUES ({now}, 'rinscal', 'migrate', 'schema 2',"
                      " 'audit trail added; one active parameter set per unit enforced')")},
      // 3: why a session ended aborted or failed (a full disk, a lost unit, a
      // cancel), so the archive shows it with the session.
      {QStringLiteral("ALTER TABLE sessions ADD COLUMN end_reason TEXT NOT NULL DEFAULT ''"),
       QStringLiteral("INSERT INTO audit (time_utc, who, action, object, details)"
                      " VALUES ({now}, 'rinscal', 'migrate', 'schema 3',"
                      " 'sessions keep the reason they ended')")},
      // 4: verifications by free inertial navigation, each kept with the
      // session whose parameters it navigated with.
      {QStringLiteral("CREATE TABLE verifications ("
                      " id {id},"
                      " session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,"
                      " log_path TEXT NOT NULL DEFAULT '',"
                      " log_sha256 TEXT NOT NULL DEFAULT '',"
                      " result_json TEXT NOT NULL,"
                      " verdict TEXT NOT NULL CHECK (verdict IN ('pass', 'fail')),"
                      " created_utc TEXT NOT NULL)"),
       QStringLiteral("CREATE INDEX verifications_by_session ON verifications(session_id)"),
       QStringLiteral("INSERT INTO audit (time_utc, who, action, object, details)"
                      " VALUES ({now}, 'rinscal', 'migrate', 'schema 4',"
                      " 'verifications by free navigation')")},
      // 5: sessions copied between archives (a station's file and the lab's
      // server) keep one identity, and name the station that recorded them.
      {QStringLiteral("ALTER TABLE sessions ADD COLUMN uid TEXT NOT NULL DEFAULT ''"),
       QStringLiteral("ALTER TABLE sessions ADD COLUMN station TEXT NOT NULL DEFAULT ''"),
       QStringLiteral("UPDATE sessions SET uid = {uid}"),
       QStringLiteral("CREATE UNIQUE INDEX sessions_by_uid ON sessions(uid)"),
       QStringLiteral("INSERT INTO audit (time_utc, who, action, object, details)"
                      " VALUES ({now}, 'rinscal', 'migrate', 'schema 5',"
                      " 'sessions get a unique id and the station that recorded them')")},
      // 6: the temperature of the session's log, for the thermal
      // model fitted over a unit's sessions. NULL: the log had none, or the
      // session is older than this step.
      {QStringLiteral("ALTER TABLE sessions ADD COLUMN temperature_samples INTEGER NOT NULL DEFAULT 0"),
       QStringLiteral("ALTER TABLE sessions ADD COLUMN temperature_mean_c DOUBLE PRECISION"),
       QStringLiteral("ALTER TABLE sessions ADD COLUMN temperature_min_c DOUBLE PRECISION"),
       QStringLiteral("ALTER TABLE sessions ADD COLUMN temperature_max_c DOUBLE PRECISION"),
       QStringLiteral("ALTER TABLE sessions ADD COLUMN temperature_rate_c_per_h DOUBLE PRECISION"),
       QStringLiteral("INSERT INTO audit (time_utc, who, action, object, details)"
                      " VALUES ({now}, 'rinscal', 'migrate', 'schema 6',"
                      " 'sessions keep the temperature of their log')")},
      // 7: indexes for archives of 100,000 sessions. The browser reads the
      // newest sessions a page at a time, all units or one (sessions_by_time,
      // and sessions_by_unit now with the id that breaks ties of a start
      // time), and each page's verdicts by session (acceptance_results had
      // no index: every unit history scanned the whole table per session).
      {QStringLiteral("CREATE INDEX sessions_by_time ON sessions(started_utc, id)"),
       QStringLiteral("DROP INDEX sessions_by_unit"),
       QStringLiteral("CREATE INDEX sessions_by_unit ON sessions(unit_id, started_utc, id)"),
       QStringLiteral("CREATE INDEX acceptance_results_by_session ON acceptance_results(session_id)"),
       QStringLiteral("INSERT INTO audit (time_utc, who, action, object, details)"
                      " VALUES ({now}, 'rinscal', 'migrate', 'schema 7',"
                      " 'indexes for paging the session list and reading verdicts by session')")},
      // 8: traceability. Each session keeps the stand it ran on and its
      // certificate (rinscal-station/1), the build, and the SHA-256 of the
      // limits and the settings it was judged and run by; older sessions
      // keep empty texts (not recorded).
      {QStringLiteral("ALTER TABLE sessions ADD COLUMN station_json TEXT NOT NULL DEFAULT ''"),
       QStringLiteral("ALTER TABLE sessions ADD COLUMN software_build TEXT NOT NULL DEFAULT ''"),
       QStringLiteral("ALTER TABLE sessions ADD COLUMN limits_sha256 TEXT NOT NULL DEFAULT ''"),
       QStringLiteral("ALTER TABLE sessions ADD COLUMN settings_sha256 TEXT NOT NULL DEFAULT ''"),
       QStringLiteral(
           "INSERT INTO audit (time_utc, who, action, object, details)"
           " VALUES ({now}, 'rinscal', 'migrate', 'schema 8',"
           " 'sessions keep their station record, build and the SHA-256 of limits and settings')")}};
  return steps;
}
static_assert(Archive::kSchemaVersion == 8, "add the migration step to migrations()");

}  // namespace

QString Archive::migrate() {
  // Up to date is the common case: see that without taking the write lock.
  if (schemaVersion() == kSchemaVersion) return {};
  QSqlDatabase db = QSqlDatabase::database(connection_, false);
  QSqlQuery q(db);
  for (;;) {
    // The version is read again inside the write transaction: another program
    // may have migrated the archive since the check.
    Transaction t(*this);
    if (!t.ok()) return lastError_;
    for (const QString& statement : dialect_->migrationLock)
      if (!q.exec(statement)) return QStringLiteral("cannot lock the schema: ") + q.lastError().text();
    if (!q.exec(QString::fromLatin1(dialect_->readVersion)) || !q.next())
      return QStringLiteral("cannot read the schema version: ") + q.lastError().text();
    const int version = q.value(0).toInt();
    q.finish();
    if (version > kSchemaVersion)
      return QStringLiteral("archive schema version %1 is newer than this program's (%2)")
          .arg(version)
          .arg(kSchemaVersion);
    if (version == kSchemaVersion) return {};
    for (const QString& statement : migrations()[version])
      if (!q.exec(dialect_->expand(statement)))
        return QStringLiteral("migration to schema version %1 failed: %2")
            .arg(version + 1)
            .arg(q.lastError().text());
    if (!q.exec(QString::fromLatin1(dialect_->writeVersion).arg(version + 1)))
      return QStringLiteral("cannot set the schema version: ") + q.lastError().text();
    if (!t.commit()) return lastError_;
  }
}

int Archive::schemaVersion() const {
  if (!dialect_) return -1;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  return q.exec(QString::fromLatin1(dialect_->readVersion)) && q.next() ? q.value(0).toInt() : -1;
}

}  // namespace rinscal::db
