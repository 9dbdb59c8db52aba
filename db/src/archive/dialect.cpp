#include "dialect.h"

namespace rinscal::db {

const Dialect kSqlite{
    "QSQLITE",
    "INTEGER PRIMARY KEY",
    "BLOB",
    "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')",
    "lower(hex(randomblob(16)))",
    // WAL: readers never block the writer or each other. synchronous=NORMAL is
    // safe against corruption and keeps every commit across a process crash; a
    // power cut may lose the last commits, not the database.
    {QStringLiteral("PRAGMA foreign_keys = ON"), QStringLiteral("PRAGMA journal_mode = WAL"),
     QStringLiteral("PRAGMA synchronous = NORMAL")},
    "BEGIN IMMEDIATE",
    "",
    "LIKE",
    "PRAGMA user_version",
    // PRAGMA takes no bound values; the number is ours, not user data.
    "PRAGMA user_version = %1",
    {},
    "5",  // SQLITE_BUSY
    "PRAGMA integrity_check",
};

const Dialect kPostgreSql{
    "QPSQL",
    "SERIAL PRIMARY KEY",
    "BYTEA",
    "to_char(clock_timestamp() AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"')",
    "replace(gen_random_uuid()::text, '-', '')",
    // A station waits for another's row lock as long as SQLite waits for the
    // file's; CREATE ... IF NOT EXISTS would print a NOTICE on stderr.
    {QStringLiteral("SET lock_timeout = %1").arg(kLockTimeoutMs),
     QStringLiteral("SET client_min_messages = warning")},
    "BEGIN",
    " FOR NO KEY UPDATE",
    "ILIKE",
    "SELECT COALESCE(MAX(version), 0) FROM schema_version",
    // One row per step: the table is the migration history.
    "INSERT INTO schema_version (version) VALUES (%1)",
    // Two stations opening a new database at once: the second waits here and
    // then finds the schema made.
    {QStringLiteral("SELECT pg_advisory_xact_lock(7151853)"),
     QStringLiteral("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL)")},
    "55P03",  // lock_not_available
    // The server keeps its own storage; what can go wrong in a database is an
    // index left invalid (a failed build), and the archive's indexes are its rules.
    "SELECT CASE WHEN COUNT(*) = 0 THEN 'ok' ELSE 'invalid index ' || string_agg(c.relname, ', ') END"
    " FROM pg_index i JOIN pg_class c ON c.oid = i.indexrelid"
    " WHERE NOT i.indisvalid AND c.relnamespace = 'public'::regnamespace",
};

QString Dialect::expand(QString s) const {
  return s.replace(QLatin1String("{id}"), QLatin1String(id))
      .replace(QLatin1String("{blob}"), QLatin1String(blob))
      .replace(QLatin1String("{now}"), QLatin1String(now))
      .replace(QLatin1String("{uid}"), QLatin1String(uid));
}

}  // namespace rinscal::db
