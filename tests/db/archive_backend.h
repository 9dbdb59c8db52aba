#pragma once
// Which database the archive tests run on. CTest runs ArchiveTest twice: on
// SQLite files, and with RINSCAL_TEST_PG set (the server its pg_server
// fixture started, tests/db/pg_cluster.sh) on PostgreSQL, a new database per test.

#include <gtest/gtest.h>
#include <unistd.h>

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QUrl>
#include <QVariant>

#include "rinscal/db/archive.h"

namespace test {

// The server's URL (database "postgres"); empty for the SQLite run.
inline QString pgServer() { return qEnvironmentVariable("RINSCAL_TEST_PG"); }

// A connection of the test's own, for fixtures and for looking behind the
// API, to a file or an archive URL.
class RawDb {
 public:
  explicit RawDb(const QString& location) : name_(QStringLiteral("raw-%1").arg(++count_)) {
    QString why;
    const std::optional<rinscal::db::ArchiveLocation> l = rinscal::db::parseArchiveLocation(location, &why);
    EXPECT_TRUE(l) << why.toStdString();
    QSqlDatabase db = QSqlDatabase::addDatabase(
        l && l->server ? QStringLiteral("QPSQL") : QStringLiteral("QSQLITE"), name_);
    if (l && l->server) {
      db.setHostName(l->host);
      db.setPort(l->port);
      db.setUserName(l->user);
      db.setDatabaseName(l->database);
    } else {
      db.setDatabaseName(location);
    }
    EXPECT_TRUE(db.open()) << db.lastError().text().toStdString();
  }
  ~RawDb() {
    QSqlDatabase::database(name_, false).close();
    QSqlDatabase::removeDatabase(name_);
  }
  RawDb(const RawDb&) = delete;
  RawDb& operator=(const RawDb&) = delete;
  bool exec(const QString& sql) {
    QSqlQuery q(QSqlDatabase::database(name_, false));
    const bool ok = q.exec(sql);
    EXPECT_TRUE(ok) << sql.toStdString() << ": " << q.lastError().text().toStdString();
    return ok;
  }
  bool tryExec(const QString& sql) {
    QSqlQuery q(QSqlDatabase::database(name_, false));
    return q.exec(sql);
  }
  QVariant scalar(const QString& sql) {
    QSqlQuery q(QSqlDatabase::database(name_, false));
    EXPECT_TRUE(q.exec(sql) && q.next()) << sql.toStdString() << ": " << q.lastError().text().toStdString();
    return q.value(0);
  }

 private:
  static inline int count_ = 0;
  QString name_;
};

// A new, empty database on server (a URL whose database is "postgres"), as an archive URL.
inline QString newPgDatabase(const QString& server) {
  static int n = 0;
  const QString name = QStringLiteral("rinscal_t%1_%2").arg(::getpid()).arg(++n);
  {
    RawDb maintenance(server);
    maintenance.exec(QStringLiteral("CREATE DATABASE ") + name);
  }
  QUrl url(server);
  url.setPath(QLatin1Char('/') + name);
  return url.toString();
}

// Where an ArchiveTest's archive is: a file in its temporary folder, or a new database.
inline QString newArchiveLocation(const QTemporaryDir& dir) {
  return pgServer().isEmpty() ? dir.filePath(QStringLiteral("archive.sqlite")) : newPgDatabase(pgServer());
}

}  // namespace test
