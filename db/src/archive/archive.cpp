// The Archive's connection: opening a file (checked first, read-only) or a
// server, its set-up and migration, closing, and how failures are worded.

#include "rinscal/db/archive.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QSysInfo>
#include <QVariant>
#include <atomic>

#include "dialect.h"
#include "rinscal/db/provenance.h"

namespace rinscal::db {
namespace {

std::atomic<int> g_connections{0};

// Checks an existing file on a read-only connection so that a refused file
// stays byte-identical: SQLite header, PRAGMA quick_check, schema version.
QString checkExisting(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return path + QStringLiteral(": cannot read: ") + f.errorString();
  const QByteArray head = f.read(16);
  f.close();
  if (head.isEmpty()) return {};  // an empty file is an empty database
  if (head != QByteArray("SQLite format 3\0", 16))
    return path + QStringLiteral(": not an SQLite database (no SQLite header); the file was left unchanged");
  const QString name = QStringLiteral("rinscal-archive-check-%1").arg(g_connections.fetch_add(1));
  QString error;
  {
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
    db.setDatabaseName(path);
    db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_BUSY_TIMEOUT=%1").arg(kLockTimeoutMs));
    if (!db.open()) {
      error = path + QStringLiteral(": cannot open: ") + db.lastError().text();
    } else {
      QSqlQuery q(db);
      if (!q.exec(QStringLiteral("PRAGMA quick_check")) || !q.next()) {
        error = path + QStringLiteral(": damaged or not an archive (") + q.lastError().text() +
                QStringLiteral("); the file was left unchanged");
      } else if (q.value(0).toString() != QLatin1String("ok")) {
        error = path + QStringLiteral(": damaged (quick_check: ") + q.value(0).toString() +
                QStringLiteral("); the file was left unchanged");
      } else if (!q.exec(QStringLiteral("PRAGMA user_version")) || !q.next()) {
        error = path + QStringLiteral(": cannot read the schema version: ") + q.lastError().text();
      } else {
        const int version = q.value(0).toInt();
        if (version > Archive::kSchemaVersion)
          error = path + QStringLiteral(
                             ": archive schema version %1 is newer than this program's (%2); "
                             "open it with a newer RINScal. The file was left unchanged.")
                             .arg(version)
                             .arg(Archive::kSchemaVersion);
      }
    }
    db.close();
  }
  QSqlDatabase::removeDatabase(name);
  return error;
}

}  // namespace

Archive::Archive() : actor_(loginName()), station_(QSysInfo::machineHostName()) {}

Archive::~Archive() { close(); }

QString Archive::defaultPath() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/archive.sqlite");
}

QString Archive::recordingsFolder() const {
  if (isServer())
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recordings");
  return QFileInfo(path_).absolutePath() + QStringLiteral("/recordings");
}

bool Archive::isOpen() const {
  return !connection_.isEmpty() && QSqlDatabase::database(connection_, false).isOpen();
}

void Archive::close() {
  if (connection_.isEmpty()) return;
  if (QSqlDatabase::contains(connection_)) {
    {
      QSqlDatabase db = QSqlDatabase::database(connection_, false);
      db.close();
    }
    QSqlDatabase::removeDatabase(connection_);
  }
  connection_.clear();
  path_.clear();
  dialect_ = nullptr;
}

bool Archive::fail(const QString& message) const {
  lastError_ = message;
  return false;
}

bool Archive::failWith(const QSqlError& e, const QString& context) const {
  if (dialect_ && e.nativeErrorCode() == QLatin1String(dialect_->lockTimeoutCode))
    return fail(path_ + QStringLiteral(": the archive is locked by another program (its write transaction "
                                       "outlasted the %1 s wait); nothing was written")
                            .arg(kLockTimeoutMs / 1000));
  // A lost server answers no statement; the transaction it was in is gone
  // with the connection, so nothing of it was written.
  if (isServer() && !QSqlQuery(QSqlDatabase::database(connection_, false)).exec(QStringLiteral("SELECT 1")))
    return fail(path_ + QStringLiteral(": the connection to the archive server was lost (") +
                e.text().simplified() + QStringLiteral("); nothing of this change was written"));
  return fail(context + e.text());
}

bool Archive::exec(QSqlQuery& q) const {
  if (!q.exec()) return failWith(q.lastError(), {});
  lastError_.clear();  // every call runs a statement, so a call that succeeds leaves no stale error
  return true;
}

QString Archive::open(const QString& location) {
  close();
  lastError_.clear();
  QString why;
  const std::optional<ArchiveLocation> l = parseArchiveLocation(location, &why);
  if (!l) return lastError_ = why;
  const Dialect& dialect = l->server ? kPostgreSql : kSqlite;
  if (!QSqlDatabase::isDriverAvailable(QLatin1String(dialect.driver)))
    return lastError_ = location + QStringLiteral(": the Qt SQL driver %1 is not installed (Debian: %2)")
                                       .arg(QLatin1String(dialect.driver),
                                            l->server ? QStringLiteral("libqt5sql5-psql, libqt6sql6-psql")
                                                      : QStringLiteral("libqt5sql5-sqlite"));
  connection_ = QStringLiteral("rinscal-archive-%1").arg(g_connections.fetch_add(1));
  dialect_ = &dialect;
  location_ = *l;
  path_ = location;
  QString err = l->server ? openServer(*l) : openFile(location);
  if (err.isEmpty()) {
    QSqlQuery q(QSqlDatabase::database(connection_, false));
    for (const QString& statement : dialect.setup) {
      if (!q.exec(statement)) {
        err =
            location + QStringLiteral(": ") + statement + QStringLiteral(" failed: ") + q.lastError().text();
        break;
      }
    }
  }
  if (err.isEmpty() && !l->server) {
    QSqlQuery q(QSqlDatabase::database(connection_, false));
    if (q.exec(QStringLiteral("PRAGMA journal_mode")) && q.next() &&
        q.value(0).toString() != QLatin1String("wal"))
      err = location + QStringLiteral(": cannot switch to WAL journal mode");
  }  // the query is gone before the migration: SQLite refuses to commit while a statement is still reading
  if (err.isEmpty()) {
    const QString migrated = migrate();
    if (!migrated.isEmpty()) err = location + QStringLiteral(": ") + migrated;
  }
  if (!err.isEmpty()) {
    close();
    return lastError_ = err;
  }
  lastError_.clear();
  return {};
}

QString Archive::openFile(const QString& path) {
  if (QFileInfo::exists(path)) {
    // Without any write permission bit the file is meant to be read only;
    // honoured even for root, whom the file system would let write.
    constexpr QFileDevice::Permissions kWrite =
        QFileDevice::WriteOwner | QFileDevice::WriteGroup |
        QFileDevice::WriteOther;  // mode bits; WriteUser asks access()
    if (!(QFileInfo(path).permissions() & kWrite))
      return path + QStringLiteral(": the archive file is read-only; nothing was changed");
    const QString refused = checkExisting(path);
    if (!refused.isEmpty()) return refused;
  } else if (!QDir().mkpath(QFileInfo(path).absolutePath())) {
    return path + QStringLiteral(": cannot create its folder");
  }
  QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), connection_);
  db.setDatabaseName(path);
  db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(kLockTimeoutMs));
  if (!db.open()) return path + QStringLiteral(": cannot open: ") + db.lastError().text();
  return {};
}

QString Archive::openServer(const ArchiveLocation& l) {
  QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), connection_);
  db.setHostName(l.host);
  if (l.port > 0) db.setPort(l.port);
  db.setDatabaseName(l.database);
  db.setUserName(l.user);
  // No password: libpq reads PGPASSWORD or the password file itself. A server
  // that does not answer is reported in seconds, not after TCP's minutes.
  QString options = QStringLiteral("connect_timeout=10");
  if (!l.sslmode.isEmpty()) options += QStringLiteral(";sslmode=") + l.sslmode;
  db.setConnectOptions(options);
  if (!db.open())
    return path_ + QStringLiteral(": cannot connect to the archive server: ") +
           db.lastError().text().simplified();
  return {};
}

QString Archive::integrityCheck() const {
  if (!dialect_) return QStringLiteral("the archive is not open");
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  if (!q.exec(QString::fromLatin1(dialect_->integrityCheck))) return q.lastError().text();
  QStringList lines;
  while (q.next()) lines << q.value(0).toString();
  return lines.join(QLatin1Char('\n'));
}

}  // namespace rinscal::db
