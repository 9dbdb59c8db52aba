// The shared archive on a real PostgreSQL server (RINSCAL_TEST_PG, CTest's
// pg_server fixture): stations writing at the same time, and a server that
// goes away in the middle of a write. Run only as pg.ArchiveServer.*; without
// a server they fail, never skip.
#include <gtest/gtest.h>

#include <QFile>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QUrl>
#include <cmath>
#include <cstdio>
#include <memory>

#include "archive_backend.h"
#include "qt_print.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/archive_push.h"

using namespace rinscal::db;
using test::RawDb;

namespace {

QString server() {
  const QString url = test::pgServer();
  EXPECT_FALSE(url.isEmpty())
      << "RINSCAL_TEST_PG is not set: these tests run through CTest (pg.ArchiveServer.*)";
  return url;
}

QProcess* startWriter(const QStringList& args) {
  auto* p = new QProcess;
  p->setProgram(QStringLiteral(RINSCAL_ARCHIVE_WRITER));
  p->setArguments(args);
  p->start();
  EXPECT_TRUE(p->waitForStarted()) << p->errorString().toStdString();
  return p;
}

QString pgCluster(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral("bash"), QStringList{QStringLiteral(RINSCAL_PG_CLUSTER)} + args);
  EXPECT_TRUE(p.waitForFinished(120000));
  EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
  return QString::fromLocal8Bit(p.readAllStandardOutput()).trimmed();
}

}  // namespace

// Two stations each archive 50 sessions of the same two units at the same
// time, every estimate made active: no session, set or verdict is lost, and
// each unit ends with exactly one active set.
TEST(ArchiveServer, TwoStationsArchivingAtOnceLoseNothing) {
  const QString url = test::newPgDatabase(server());
  {
    Archive a;  // the schema first, so that the stations race on data, not on migrating
    ASSERT_EQ(a.open(url), QString());
  }
  std::unique_ptr<QProcess> one(
      startWriter({QStringLiteral("sessions"), url, QStringLiteral("bench-1"), QStringLiteral("50")}));
  std::unique_ptr<QProcess> two(
      startWriter({QStringLiteral("sessions"), url, QStringLiteral("bench-2"), QStringLiteral("50")}));
  for (QProcess* p : {one.get(), two.get()}) {
    ASSERT_TRUE(p->waitForFinished(300000));
    EXPECT_EQ(p->exitCode(), 0) << p->readAllStandardError().toStdString();
  }
  Archive a;
  ASSERT_EQ(a.open(url), QString());
  const QList<SessionRecord> sessions = a.listSessions();
  ASSERT_EQ(sessions.size(), 100);
  QSet<QString> uids;
  int perStation[2] = {0, 0};
  for (const SessionRecord& s : sessions) {
    uids.insert(s.uid);
    EXPECT_EQ(s.state, SessionState::Complete);
    EXPECT_EQ(a.parameterSets(s.id).size(), 1);
    EXPECT_EQ(a.acceptanceResults(s.id).size(), 1);
    ++perStation[s.station == QLatin1String("bench-2")];
  }
  EXPECT_EQ(uids.size(), 100);
  EXPECT_EQ(perStation[0], 50);
  EXPECT_EQ(perStation[1], 50);
  RawDb raw(url);
  EXPECT_EQ(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM parameter_sets WHERE active = 1")).toInt(), 2);
  for (const char* unit : {"RINS-A", "RINS-B"}) {
    const std::optional<ParameterSetRecord> active = a.activeParameterSet(QString::fromLatin1(unit));
    ASSERT_TRUE(active) << unit;
  }
  // Every activation is in the audit trail, each in its own transaction.
  EXPECT_EQ(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM audit WHERE action = 'activate'")).toInt(), 100);
}

// A push into a server that is stopped (immediate shutdown) while it copies:
// the push stops with a clear message, every session that arrived is whole,
// and pushing again after the restart copies exactly the rest.
TEST(ArchiveServer, TheServerStoppedInTheMiddleOfAPushLeavesNothingHalfWritten) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  // As root the server runs as the user postgres, who must reach its folder.
  QFile::setPermissions(dir.path(), QFile::permissions(dir.path()) | QFile::ExeOther | QFile::ExeGroup);
  const QString clusterDir = dir.filePath(QStringLiteral("pg"));
  const QString privateServer = pgCluster({QStringLiteral("start"), clusterDir});
  const QString url = test::newPgDatabase(privateServer);

  constexpr int kSessions = 120;
  const QString stationPath = dir.filePath(QStringLiteral("station.sqlite"));
  {
    Archive station;
    ASSERT_EQ(station.open(stationPath), QString());
    rinscal::ParameterSet set;
    History h;
    h.columns = QStringList{QStringLiteral("t_s"), QStringLiteral("x"), QStringLiteral("y")};
    for (int i = 0; i < 3000; ++i) h.values.insert(h.values.end(), {i * 0.1, std::sin(i * 0.01), i * 1e-3});
    for (int i = 0; i < kSessions; ++i) {
      NewSession s;
      s.unitSerial = QStringLiteral("RINS-%1").arg(i % 4);
      const auto id = station.createSession(s);
      ASSERT_TRUE(id && station.addParameterSet(*id, ParameterKind::Estimate, set, true) &&
                  station.addParameterSet(*id, ParameterKind::Truth, set) &&
                  station.storeAcceptance(*id, QStringLiteral("{}"), true, QStringLiteral("{}")) &&
                  station.storeVerification(*id, QString(), true, QStringLiteral("{}")) &&
                  station.storeHistory(*id, h) && station.finishSession(*id, SessionState::Complete))
          << station.lastError().toStdString();
    }
  }
  {
    Archive a;  // the schema, so that the first commits come fast
    ASSERT_EQ(a.open(url), QString());
  }
  std::unique_ptr<QProcess> push(startWriter({QStringLiteral("push"), stationPath, url}));
  int copiedBeforeStop = 0;
  while (copiedBeforeStop < 10 && push->state() == QProcess::Running) {
    push->waitForReadyRead(100);
    while (push->canReadLine())
      if (push->readLine().startsWith("copied")) ++copiedBeforeStop;
  }
  pgCluster({QStringLiteral("stop"), clusterDir, QStringLiteral("immediate")});
  ASSERT_TRUE(push->waitForFinished(60000));
  // Its last line; libpq and Qt's warnings come before it.
  const QString message =
      QString::fromLocal8Bit(push->readAllStandardError()).trimmed().split(QLatin1Char('\n')).last();
  EXPECT_EQ(push->exitCode(), 1) << "the push ended before the stop: make the sessions bigger";
  EXPECT_TRUE(message.startsWith(url + QStringLiteral(": the connection to the archive server was lost (")))
      << message.toStdString();
  EXPECT_TRUE(message.endsWith(QStringLiteral("nothing of this change was written")))
      << message.toStdString();

  pgCluster({QStringLiteral("restart"), clusterDir});
  Archive station, lab;
  ASSERT_EQ(station.open(stationPath), QString());
  ASSERT_EQ(lab.open(url), QString());
  const QList<SessionRecord> arrived = lab.listSessions();
  EXPECT_GE(arrived.size(), copiedBeforeStop);
  EXPECT_LT(arrived.size(), kSessions);
  for (const SessionRecord& s : arrived) {
    const std::optional<SessionBundle> b = lab.bundle(s.id);
    ASSERT_TRUE(b) << lab.lastError().toStdString();
    EXPECT_EQ(b->parameterSets.size(), 2) << s.uid.toStdString();
    EXPECT_EQ(b->acceptance.size(), 1);
    EXPECT_EQ(b->verifications.size(), 1);
    ASSERT_TRUE(b->history);
    EXPECT_EQ(b->history->rows(), 3000);
  }
  std::printf("stopped after %d commits seen; %lld sessions arrived, each whole\n", copiedBeforeStop,
              static_cast<long long>(arrived.size()));
  const PushReport rest = pushSessions(station, lab);
  EXPECT_EQ(rest.error, QString());
  EXPECT_EQ(rest.copied.size() + arrived.size(), kSessions);
  EXPECT_EQ(rest.alreadyThere, arrived.size());
  const PushReport again = pushSessions(station, lab);
  EXPECT_TRUE(again.copied.isEmpty());
  EXPECT_EQ(again.alreadyThere, kSessions);
  RawDb raw(url);
  EXPECT_EQ(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM parameter_sets WHERE active = 1")).toInt(), 4);
  lab.close();
  pgCluster({QStringLiteral("stop"), clusterDir});
}

// A server that asks for a password: RINScal takes it only from libpq's own
// means, PGPASSWORD or the password file, and never shows it.
TEST(ArchiveServer, ThePasswordComesFromLibpqAndIsNeverShown) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  QFile::setPermissions(dir.path(), QFile::permissions(dir.path()) | QFile::ExeOther | QFile::ExeGroup);
  const QString clusterDir = dir.filePath(QStringLiteral("pg"));
  const QString password = QStringLiteral("Wz9-secret");
  QUrl url(pgCluster({QStringLiteral("start"), clusterDir, password}));
  const QString location = url.toString();
  qunsetenv("PGPASSWORD");
  qputenv("PGPASSFILE", QFile::encodeName(dir.filePath(QStringLiteral("none"))));
  {
    Archive a;
    const QString error = a.open(location);
    EXPECT_TRUE(error.startsWith(location + QStringLiteral(": cannot connect to the archive server: ")))
        << error.toStdString();
    EXPECT_FALSE(a.isOpen());
  }
  {
    qputenv("PGPASSWORD", "wrong");
    Archive a;
    const QString error = a.open(location);
    EXPECT_TRUE(error.contains(QStringLiteral("password authentication failed"))) << error.toStdString();
    EXPECT_FALSE(error.contains(QStringLiteral("wrong")));
    qunsetenv("PGPASSWORD");
  }
  {
    qputenv("PGPASSWORD", password.toUtf8());
    Archive a;
    EXPECT_EQ(a.open(location), QString());
    EXPECT_TRUE(a.isServer());
    qunsetenv("PGPASSWORD");
  }
  {
    // The password file: host (the socket folder), port, database, user, password.
    const QString passfile = dir.filePath(QStringLiteral("pgpass"));
    QFile f(passfile);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QStringLiteral("%1:%2:*:rinscal:%3\n").arg(clusterDir).arg(url.port()).arg(password).toUtf8());
    f.close();
    f.setPermissions(QFile::ReadOwner | QFile::WriteOwner);  // libpq ignores a file others can read
    qputenv("PGPASSFILE", QFile::encodeName(passfile));
    Archive a;
    EXPECT_EQ(a.open(location), QString());
    ASSERT_TRUE(a.createSession([] {
      NewSession s;
      s.unitSerial = QStringLiteral("RINS-P");
      return s;
    }()));
    // Nothing the archive keeps holds the password.
    for (const AuditEntry& e : a.audit()) EXPECT_FALSE(e.details.contains(password));
    EXPECT_FALSE(a.path().contains(password));
  }
  qunsetenv("PGPASSFILE");
  pgCluster({QStringLiteral("stop"), clusterDir});
}
