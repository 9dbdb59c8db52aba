#pragma once
// What differs between the two archive databases, SQLite (one file per
// station) and PostgreSQL (a lab's shared server), in one place: the rest of
// the archive is one code path of portable SQL.

#include <QString>
#include <QStringList>

namespace rinscal::db {

struct Dialect {
  const char* driver;  // the Qt SQL driver
  // Tokens of the migration steps: "{id}" an autoincrement primary key,
  // "{blob}" the binary type, "{now}" the UTC time as stored
  // (2026-12-01T08:30:00.250Z), "{uid}" 32 random hex digits (per row).
  const char* id;
  const char* blob;
  const char* now;
  const char* uid;
  // Statements run on every new connection.
  QStringList setup;
  // Starts a write transaction. SQLite's BEGIN IMMEDIATE takes the file's one
  // write lock up front; PostgreSQL writers lock only the rows they change
  // (lockRows), so stations archiving different units never wait.
  const char* begin;
  // Appended to a SELECT inside a transaction: locks its rows till the commit
  // (NO KEY: the foreign-key checks of concurrent inserts are not blocked).
  // Empty for SQLite, whose writers are serialised by BEGIN IMMEDIATE.
  const char* lockRows;
  // Case-insensitive LIKE (SQLite's LIKE is, for ASCII).
  const char* like;
  // The schema version: read outside a transaction (-1 when unreadable),
  // written in the migration's transaction after the lock statements.
  const char* readVersion;
  const char* writeVersion;  // %1: the version
  QStringList migrationLock;
  // The native error code of a lock wait that ran out.
  const char* lockTimeoutCode;
  // "ok", or what the check found (several rows, one finding each).
  const char* integrityCheck;

  QString expand(QString statement) const;
};

extern const Dialect kSqlite;
extern const Dialect kPostgreSql;

// Waits of a writer for another's lock, in both databases.
inline constexpr int kLockTimeoutMs = 5000;

}  // namespace rinscal::db
