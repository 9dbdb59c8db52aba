// Fault injection on the archive: a read-only file, a file locked by another
// process's write transaction, a truncated file, a URL for a file name. Each gives a clear message
// naming the file and changes nothing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include "qt_print.h"
#include "rinscal/db/archive.h"

using namespace rinscal::db;

namespace {

QByteArray sha256(const QString& path) {
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly));
  return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
}

// An archive with two sessions, closed (the WAL checkpointed into the file).
QString makeArchive(const QTemporaryDir& dir) {
  const QString path = dir.filePath(QStringLiteral("archive.sqlite"));
  Archive a;
  EXPECT_EQ(a.open(path), QString());
  for (const char* unit : {"RINS-1", "RINS-2"}) {
    NewSession s;
    s.unitSerial = QString::fromLatin1(unit);
    EXPECT_TRUE(a.createSession(s));
  }
  return path;
}

}  // namespace

TEST(ArchiveFaults, ReadOnlyFileIsRefusedAndLeftAlone) {
  QTemporaryDir dir;
  const QString path = makeArchive(dir);
  ASSERT_EQ(::chmod(path.toLocal8Bit().constData(), 0444), 0);
  const QByteArray before = sha256(path);
  Archive a;
  EXPECT_EQ(a.open(path), path + QStringLiteral(": the archive file is read-only; nothing was changed"));
  EXPECT_FALSE(a.isOpen());
  EXPECT_EQ(sha256(path), before);
}

TEST(ArchiveFaults, AUrlIsRefusedNotTakenForAFileName) {
  // Before, "postgresql://..." made a folder "postgresql:" in the working
  // folder and an SQLite file in it. Now a server URL is one, and anything
  // else with a scheme is refused.
  QTemporaryDir dir;
  const QString cwd = QDir::currentPath();
  ASSERT_TRUE(QDir::setCurrent(dir.path()));
  const QString usage = QStringLiteral(
      "an archive is an SQLite file or postgresql://USER@HOST:PORT/DBNAME[?host=/socket/dir&sslmode=MODE]");
  const std::pair<const char*, QString> refused[] = {
      {"mysql://lab/rinscal", QStringLiteral(": unknown archive scheme \"mysql:\"; ") + usage},
      {"sqlite:archive.sqlite", QStringLiteral(": unknown archive scheme \"sqlite:\"; ") + usage},
      {"postgres:/typo", QStringLiteral(": not a valid archive URL; ") + usage},
      {"postgresql://postgres@127.0.0.1:5432", QStringLiteral(": names no database (…/DBNAME); ") + usage},
      {"postgresql://u@h/db?sslmode=always",
       QStringLiteral(
           ": sslmode \"always\" is not one of disable, allow, prefer, require, verify-ca, verify-full")},
      {"postgresql://u@h/db?password=x",
       QStringLiteral(": unknown parameter \"password\" (host and sslmode are understood)")},
  };
  for (const auto& [url, why] : refused) {
    Archive a;
    EXPECT_EQ(a.open(QString::fromLatin1(url)), QString::fromLatin1(url) + why);
    EXPECT_FALSE(a.isOpen());
  }
  EXPECT_TRUE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot).isEmpty());
  QDir::setCurrent(cwd);
  // A file whose name has a colon after a folder is still a file.
  Archive a;
  EXPECT_EQ(a.open(dir.filePath(QStringLiteral("lab:2.sqlite"))), QString());
}

TEST(ArchiveFaults, APasswordInTheUrlIsRefusedAndNeverShown) {
  Archive a;
  const QString error = a.open(QStringLiteral("postgresql://qe:s3cret@lab-db:5432/rinscal"));
  EXPECT_EQ(error,
            QStringLiteral("postgresql://qe@lab-db:5432/rinscal: a password in the URL is not taken (it "
                           "would show in process lists and logs); give it by PGPASSWORD or the password "
                           "file (~/.pgpass, PGPASSFILE)"));
  EXPECT_FALSE(error.contains(QStringLiteral("s3cret")));
}

TEST(ArchiveFaults, AServerThatIsNotThereGivesAClearMessage) {
  QTemporaryDir dir;  // a socket folder with no server in it
  const QString url = QStringLiteral("postgresql://rinscal@localhost:5433/rinscal?host=") + dir.path();
  Archive a;
  const QString error = a.open(url);
  EXPECT_TRUE(error.startsWith(url + QStringLiteral(": cannot connect to the archive server: ")))
      << error.toStdString();
  EXPECT_TRUE(error.contains(dir.path())) << error.toStdString();  // libpq names the socket it tried
  EXPECT_FALSE(a.isOpen());
}

TEST(ArchiveFaults, TruncatedFileIsRefusedAndLeftAlone) {
  QTemporaryDir dir;
  const QString path = makeArchive(dir);
  {
    QFile f(path);
    ASSERT_TRUE(f.resize(f.size() / 2));
  }
  const QByteArray before = sha256(path);
  Archive a;
  const QString err = a.open(path);
  EXPECT_TRUE(err.startsWith(path + QStringLiteral(": damaged"))) << err.toStdString();
  EXPECT_TRUE(err.endsWith(QStringLiteral("the file was left unchanged"))) << err.toStdString();
  EXPECT_EQ(sha256(path), before);
}

TEST(ArchiveFaults, LockedByAnotherProcessGivesAClearMessage) {
  QTemporaryDir dir;
  const QString path = makeArchive(dir);
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Another program: plain SQLite, holding a write transaction open.
    sqlite3* db = nullptr;
    if (sqlite3_open(path.toLocal8Bit().constData(), &db) != SQLITE_OK ||
        sqlite3_exec(db, "BEGIN IMMEDIATE; INSERT INTO units(serial) VALUES('LOCKER');", nullptr, nullptr,
                     nullptr) != SQLITE_OK)
      _exit(2);
    if (::write(ready[1], "x", 1) != 1) _exit(3);
    ::sleep(60);  // killed by the parent long before
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  Archive a;
  // Reading needs no write lock (WAL): opening and listing work.
  ASSERT_EQ(a.open(path), QString());
  EXPECT_EQ(a.listSessions().size(), 2);
  // Writing waits the busy timeout (5 s), then says why.
  NewSession s;
  s.unitSerial = QStringLiteral("RINS-3");
  EXPECT_FALSE(a.createSession(s));
  EXPECT_TRUE(a.lastError().contains(QStringLiteral("locked by another program")))
      << a.lastError().toStdString();
  EXPECT_TRUE(a.lastError().startsWith(path)) << a.lastError().toStdString();
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  ::close(ready[0]);
  ::close(ready[1]);
  // Nothing of either writer got in: the killed transaction rolled back.
  EXPECT_EQ(a.listSessions().size(), 2);
  EXPECT_TRUE(a.createSession(s)) << a.lastError().toStdString();
  for (const UnitRecord& u : a.units()) EXPECT_NE(u.serial, QStringLiteral("LOCKER"));
}
