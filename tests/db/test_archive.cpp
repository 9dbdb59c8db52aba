#include <gtest/gtest.h>

#include <QCryptographicHash>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSet>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QSysInfo>
#include <QTemporaryDir>
#include <QVariant>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include "archive_backend.h"
#include "qt_print.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/archive_push.h"
#include "rinscal/db/unit_history.h"

using namespace rinscal::db;
using test::RawDb;

namespace {

QByteArray fileBytes(const QString& path) {
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly));
  return f.readAll();
}

const char* kParams = R"({"format": "rinscal-params/1",
  "gyro": {"bias_dph": [0.03, -0.02, 0.04], "scale_ppm": [30, -45, 12],
           "misalignment_arcsec": {"yx": 120, "zx": -300, "zy": 900}},
  "accel": {"bias_ug": [400, -650, 800], "scale_ppm": [-80, 55, 20],
            "misalignment_arcsec": {"xy": 10, "xz": -20, "yx": 30, "yz": -40, "zx": 50, "zy": 60},
            "quadratic_ug_per_g2": [5, 15, 30], "inner_lever_arm_mm": [3, -1.5, 0]},
  "outer_lever_arm_mm": [50, -20, 100]})";

rinscal::ParameterSet params(double gyro_bias_x_dph = 0.03) {
  rinscal::ParameterSet p = rinscal::params_from_json(kParams);
  p.value.gyro_bias.x() = gyro_bias_x_dph * 3.14159265358979323846 / 180.0 / 3600.0;
  return p;
}

// A warming session's temperature, with values that are not round in binary.
rinscal::SessionTemperature temperature(double mean_c) {
  rinscal::SessionTemperature t;
  t.samples = 74000;
  t.mean_c = mean_c;
  t.min_c = mean_c - 0.7;
  t.max_c = mean_c + 0.9;
  t.rate_c_per_h = 3.1;
  return t;
}

// Doubles stored as DOUBLE PRECISION come back bit for bit, in SQLite (REAL,
// 8 bytes) and PostgreSQL (float8, passed as text with 17 digits or binary).
void expectTemperature(const rinscal::SessionTemperature& got, const rinscal::SessionTemperature& want) {
  EXPECT_EQ(got.samples, want.samples);
  EXPECT_EQ(got.mean_c, want.mean_c);
  EXPECT_EQ(got.min_c, want.min_c);
  EXPECT_EQ(got.max_c, want.max_c);
  EXPECT_EQ(got.rate_c_per_h, want.rate_c_per_h);
}

NewSession newSession(const QString& unit, const QString& op = QStringLiteral("li")) {
  NewSession s;
  s.unitSerial = unit;
  s.operatorName = op;
  s.source = SessionSource::Simulation;
  s.rotationPathJson = QStringLiteral(R"({"format": "rinscal-path/1"})");
  s.settingsJson = QStringLiteral(R"({"rounds": 2})");
  s.softwareVersion = QStringLiteral("0.1.0");
  return s;
}

// The tests of the archive's behaviour, run on SQLite and on PostgreSQL
// (archive_backend.h); path_ is the file or the database URL.
class ArchiveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    path_ = test::newArchiveLocation(dir_);
  }
  QTemporaryDir dir_;
  QString path_;
};

// The tests of the SQLite file itself (its header, pages, PRAGMAs).
class ArchiveFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    path_ = dir_.filePath(QStringLiteral("archive.sqlite"));
  }
  QTemporaryDir dir_;
  QString path_;
};

}  // namespace

TEST_F(ArchiveTest, NewArchiveIsAtTheCurrentSchema) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  EXPECT_TRUE(a.isOpen());
  EXPECT_EQ(a.isServer(), !test::pgServer().isEmpty());
  EXPECT_EQ(a.schemaVersion(), Archive::kSchemaVersion);
  EXPECT_EQ(a.integrityCheck(), QStringLiteral("ok"));
  RawDb raw(path_);
  if (a.isServer()) {
    // One row per migration step.
    EXPECT_EQ(raw.scalar(QStringLiteral(
                             "SELECT string_agg(version::text, ',' ORDER BY version) FROM schema_version"))
                  .toString(),
              QStringLiteral("1,2,3,4,5,6,7,8"));
  } else {
    EXPECT_EQ(raw.scalar(QStringLiteral("PRAGMA journal_mode")).toString(), QStringLiteral("wal"));
    EXPECT_EQ(raw.scalar(QStringLiteral("PRAGMA user_version")).toInt(), 8);
  }
}

TEST_F(ArchiveTest, ANewerSchemaIsRefused) {
  {
    Archive a;
    ASSERT_EQ(a.open(path_), QString());
  }
  {
    RawDb raw(path_);
    raw.exec(test::pgServer().isEmpty() ? QStringLiteral("PRAGMA user_version = 9")
                                        : QStringLiteral("INSERT INTO schema_version (version) VALUES (9)"));
  }
  Archive a;
  const QString error = a.open(path_);
  EXPECT_TRUE(
      error.startsWith(path_ + QStringLiteral(": archive schema version 9 is newer than this program's (8)")))
      << error.toStdString();
  EXPECT_FALSE(a.isOpen());
}

TEST_F(ArchiveTest, DefaultPathIsInAppData) {
  EXPECT_EQ(Archive::defaultPath(), QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                                        QStringLiteral("/archive.sqlite"));
}

TEST_F(ArchiveTest, SessionLifecycleKeepsEveryField) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  const QString log = dir_.filePath(QStringLiteral("run.rlog"));
  {
    QFile f(log);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("first part");
  }
  NewSession ns = newSession(QStringLiteral("RINS-1"));
  ns.source = SessionSource::Device;
  ns.logPath = log;
  ns.notes = QStringLiteral("marble 2");
  ns.startedUtc = QDateTime(QDate(2026, 12, 1), QTime(8, 30, 0, 250), Qt::UTC);
  const std::optional<qint64> id = a.createSession(ns);
  ASSERT_TRUE(id) << a.lastError().toStdString();
  std::optional<SessionRecord> s = a.session(*id);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->unitSerial, QStringLiteral("RINS-1"));
  EXPECT_EQ(s->operatorName, QStringLiteral("li"));
  EXPECT_EQ(s->startedUtc, ns.startedUtc);
  EXPECT_FALSE(s->endedUtc.isValid());
  EXPECT_EQ(s->source, SessionSource::Device);
  EXPECT_EQ(s->state, SessionState::Recording);
  EXPECT_EQ(s->logSha256,
            QString::fromLatin1(QCryptographicHash::hash("first part", QCryptographicHash::Sha256).toHex()));
  EXPECT_EQ(s->rotationPathJson, ns.rotationPathJson);
  EXPECT_EQ(s->settingsJson, ns.settingsJson);
  EXPECT_EQ(s->softwareVersion, QStringLiteral("0.1.0"));
  EXPECT_EQ(s->notes, QStringLiteral("marble 2"));
  EXPECT_EQ(s->uid.size(), 32);
  EXPECT_EQ(s->station, QSysInfo::machineHostName());

  {
    QFile f(log);
    ASSERT_TRUE(f.open(QIODevice::Append));
    f.write(", and the rest");
  }
  ASSERT_TRUE(a.finishSession(*id, SessionState::Complete)) << a.lastError().toStdString();
  s = a.session(*id);
  EXPECT_EQ(s->state, SessionState::Complete);
  EXPECT_TRUE(s->endedUtc.isValid());
  EXPECT_GE(s->endedUtc, s->startedUtc);
  // The hash is of the finished log.
  EXPECT_EQ(s->logSha256,
            QString::fromLatin1(
                QCryptographicHash::hash("first part, and the rest", QCryptographicHash::Sha256).toHex()));
  ASSERT_TRUE(a.updateSessionState(*id, SessionState::Failed));
  EXPECT_EQ(a.session(*id)->state, SessionState::Failed);
  EXPECT_FALSE(a.updateSessionState(*id + 100, SessionState::Failed));
  EXPECT_EQ(a.lastError(), QStringLiteral("no session %1").arg(*id + 100));
  EXPECT_EQ(s->endReason, QString());

  // An aborted session keeps why, in the session and in the audit trail.
  const QString why = QStringLiteral("recording: /data/x.rlog: cannot write: No space left on device");
  ASSERT_TRUE(a.finishSession(*id, SessionState::Aborted, why));
  EXPECT_EQ(a.session(*id)->state, SessionState::Aborted);
  EXPECT_EQ(a.session(*id)->endReason, why);
  RawDb raw(path_);
  EXPECT_EQ(raw.scalar(QStringLiteral("SELECT details FROM audit WHERE action = 'finish' ORDER BY id DESC"))
                .toString(),
            QStringLiteral("aborted: ") + why);
}

TEST_F(ArchiveTest, TheSessionTemperatureRoundTripsAndIsNullWithoutOne) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  const auto warm = a.createSession(newSession(QStringLiteral("RINS-1")));
  const auto none = a.createSession(newSession(QStringLiteral("RINS-1")));
  ASSERT_TRUE(warm && none);
  EXPECT_FALSE(a.session(*warm)->temperature.known());  // until it is stored
  ASSERT_TRUE(a.storeTemperature(*warm, temperature(20.123456789))) << a.lastError().toStdString();
  expectTemperature(a.session(*warm)->temperature, temperature(20.123456789));
  expectTemperature(a.listSessions()[1].temperature, temperature(20.123456789));
  EXPECT_EQ(a.audit(1)[0].action, QStringLiteral("temperature"));
  EXPECT_EQ(a.audit(1)[0].details, QStringLiteral("mean 20.12 degC, min 19.42, max 21.02, rate 3.10 degC/h"));

  // A log without a temperature: NULL in every column, whatever the fields held.
  rinscal::SessionTemperature unknown = temperature(5.0);
  unknown.samples = 0;
  ASSERT_TRUE(a.storeTemperature(*none, unknown));
  EXPECT_FALSE(a.session(*none)->temperature.known());
  EXPECT_TRUE(std::isnan(a.session(*none)->temperature.mean_c));
  RawDb raw(path_);
  EXPECT_EQ(
      raw.scalar(QStringLiteral("SELECT COUNT(*) FROM sessions WHERE id = %1 AND temperature_mean_c IS NULL"
                                " AND temperature_min_c IS NULL AND temperature_max_c IS NULL"
                                " AND temperature_rate_c_per_h IS NULL AND temperature_samples = 0")
                     .arg(*none))
          .toInt(),
      1);
  EXPECT_FALSE(a.storeTemperature(*none + 100, temperature(1.0)));
  EXPECT_EQ(a.lastError(), QStringLiteral("no session %1").arg(*none + 100));
}

TEST_F(ArchiveTest, AcceptedSessionsComeWithEstimateSigmaAndTemperature) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  rinscal::ParameterSet withSigma = params(0.01);
  withSigma.sigma = rinscal::ImuErrors::from_vector(withSigma.value.to_vector().cwiseAbs() / 10.0);
  // Oldest first: accepted and warm, failed, accepted without a temperature,
  // still recording, and another unit's.
  const char* const starts[] = {"2026-01-01T08:00:00Z", "2026-02-01T08:00:00Z", "2026-03-01T08:00:00Z",
                                "2026-04-01T08:00:00Z"};
  QList<qint64> ids;
  for (int i = 0; i < 4; ++i) {
    NewSession ns = newSession(QStringLiteral("RINS-1"));
    ns.startedUtc = QDateTime::fromString(QString::fromLatin1(starts[i]), Qt::ISODate);
    const auto id = a.createSession(ns);
    ASSERT_TRUE(id);
    ids << *id;
    ASSERT_TRUE(a.addParameterSet(*id, ParameterKind::Estimate, i == 0 ? withSigma : params(0.02 * i)));
  }
  ASSERT_TRUE(a.storeTemperature(ids[0], temperature(35.0)));
  ASSERT_TRUE(a.storeAcceptance(ids[0], QStringLiteral("{}"), true, QStringLiteral("{}")));
  ASSERT_TRUE(a.storeTemperature(ids[1], temperature(10.0)));
  ASSERT_TRUE(a.storeAcceptance(ids[1], QStringLiteral("{}"), false, QStringLiteral("{}")));
  ASSERT_TRUE(a.storeAcceptance(ids[2], QStringLiteral("{}"), true, QStringLiteral("{}")));
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(a.finishSession(ids[i], SessionState::Complete));
  const auto other = a.createSession(newSession(QStringLiteral("RINS-2")));
  ASSERT_TRUE(other && a.addParameterSet(*other, ParameterKind::Estimate, params()) &&
              a.storeAcceptance(*other, QStringLiteral("{}"), true, QStringLiteral("{}")) &&
              a.finishSession(*other, SessionState::Complete));

  QString why;
  const auto got = acceptedSessionsWithTemperature(a, QStringLiteral("RINS-1"), &why);
  ASSERT_TRUE(got) << why.toStdString();
  ASSERT_EQ(got->size(), 2);
  EXPECT_EQ((*got)[0].session.id, ids[0]);
  EXPECT_EQ((*got)[0].estimate.value, withSigma.value);
  // The sigma is stored in the document's units (deg/h, ppm, ...): back to SI
  // to within the rounding of one conversion each way.
  ASSERT_TRUE((*got)[0].estimate.sigma);
  EXPECT_TRUE((*got)[0].estimate.sigma->to_vector().isApprox(withSigma.sigma->to_vector(), 1e-14));
  expectTemperature((*got)[0].session.temperature, temperature(35.0));
  EXPECT_EQ((*got)[1].session.id, ids[2]);
  EXPECT_EQ((*got)[1].estimate, params(0.02 * 2));
  EXPECT_FALSE((*got)[1].session.temperature.known());
  const auto unknown = acceptedSessionsWithTemperature(a, QStringLiteral("RINS-9"), &why);
  ASSERT_TRUE(unknown);
  EXPECT_TRUE(unknown->isEmpty());
}

TEST_F(ArchiveTest, ListSessionsFiltersByUnitAndText) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  NewSession s1 = newSession(QStringLiteral("RINS-1"), QStringLiteral("zhang"));
  s1.notes = QStringLiteral("after repair");
  NewSession s2 = newSession(QStringLiteral("RINS-2"), QStringLiteral("li"));
  NewSession s3 = newSession(QStringLiteral("RINS-1"), QStringLiteral("wang"));
  const auto id1 = a.createSession(s1), id2 = a.createSession(s2), id3 = a.createSession(s3);
  ASSERT_TRUE(id1 && id2 && id3);
  auto ids = [](const QList<SessionRecord>& l) {
    QList<qint64> out;
    for (const SessionRecord& s : l) out << s.id;
    return out;
  };
  EXPECT_EQ(ids(a.listSessions()).size(), 3);
  EXPECT_EQ(ids(a.listSessions({QStringLiteral("RINS-1"), {}})),
            (QList<qint64>{*id3, *id1}));                                               // newest first
  EXPECT_EQ(ids(a.listSessions({{}, QStringLiteral("REPAIR")})), QList<qint64>{*id1});  // case-insensitive
  EXPECT_EQ(ids(a.listSessions({QStringLiteral("RINS-2"), QStringLiteral("zhang")})), QList<qint64>{});
  EXPECT_EQ(a.units().size(), 2);
}

TEST_F(ArchiveTest, ExactlyOneActiveParameterSetPerUnit) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  const auto s1 = a.createSession(newSession(QStringLiteral("RINS-1")));
  const auto s2 = a.createSession(newSession(QStringLiteral("RINS-1")));
  const auto other = a.createSession(newSession(QStringLiteral("RINS-2")));
  ASSERT_TRUE(s1 && s2 && other);
  EXPECT_FALSE(a.activeParameterSet(QStringLiteral("RINS-1")));
  const auto p1 = a.addParameterSet(*s1, ParameterKind::Estimate, params(0.01), true);
  const auto p2 = a.addParameterSet(*s2, ParameterKind::Estimate, params(0.02));
  const auto p3 = a.addParameterSet(*other, ParameterKind::Truth, params(0.03), true);
  ASSERT_TRUE(p1 && p2 && p3) << a.lastError().toStdString();
  EXPECT_EQ(a.activeParameterSet(QStringLiteral("RINS-1"))->id, *p1);

  ASSERT_TRUE(a.activateParameterSet(*p2)) << a.lastError().toStdString();
  const auto active = a.activeParameterSet(QStringLiteral("RINS-1"));
  ASSERT_TRUE(active);
  EXPECT_EQ(active->id, *p2);
  EXPECT_EQ(active->sessionId, *s2);
  EXPECT_EQ(active->parameters(), params(0.02));  // stored as rinscal-params/1, read back exactly
  EXPECT_FALSE(a.parameterSets(*s1).at(0).active);
  EXPECT_EQ(a.activeParameterSet(QStringLiteral("RINS-2"))->id, *p3);  // other units untouched
  EXPECT_EQ(a.parameterSets(*other).at(0).kind, ParameterKind::Truth);
  EXPECT_FALSE(a.activateParameterSet(*p3 + 10));
  EXPECT_EQ(a.activeParameterSet(QStringLiteral("RINS-2"))->id, *p3);  // the failed call changed nothing

  RawDb raw(path_);
  EXPECT_EQ(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM parameter_sets WHERE active = 1")).toInt(), 2);
  // The database itself refuses a second active set for a unit.
  EXPECT_FALSE(raw.tryExec(QStringLiteral("UPDATE parameter_sets SET active = 1 WHERE id = %1").arg(*p1)));
}

TEST_F(ArchiveTest, AcceptanceAndHistoryRoundTrip) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  const auto s = a.createSession(newSession(QStringLiteral("RINS-1")));
  ASSERT_TRUE(s);
  const auto r = a.storeAcceptance(*s, QStringLiteral(R"({"gyro.bias_dph": 0.005})"), false,
                                   QStringLiteral(R"({"gyro.bias.x": "fail"})"));
  ASSERT_TRUE(r) << a.lastError().toStdString();
  const QList<AcceptanceRecord> results = a.acceptanceResults(*s);
  ASSERT_EQ(results.size(), 1);
  EXPECT_FALSE(results[0].passed);
  EXPECT_EQ(results[0].limitsJson, QStringLiteral(R"({"gyro.bias_dph": 0.005})"));
  EXPECT_EQ(results[0].perParameterJson, QStringLiteral(R"({"gyro.bias.x": "fail"})"));

  History h;
  h.columns =
      QStringList{QStringLiteral("t_s"), QStringLiteral("gyro.bias.x"), QStringLiteral("σ gyro.bias.x")};
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  for (int i = 0; i < 3000; ++i) h.values.insert(h.values.end(), {i * 0.1, n(rng), std::abs(n(rng)) * 1e-9});
  ASSERT_TRUE(a.storeHistory(*s, h)) << a.lastError().toStdString();
  const std::optional<History> back = a.loadHistory(*s);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, h);  // every double bit for bit
  EXPECT_EQ(back->rows(), 3000);

  // The blob is qCompress of the documented layout.
  RawDb raw(path_);
  const QByteArray blob = raw.scalar(QStringLiteral("SELECT data FROM convergence_history")).toByteArray();
  const QByteArray plain = qUncompress(blob);
  EXPECT_EQ(plain.left(4), QByteArray("RCH1"));
  const int names = 3 * 2 + 3 + 11 + QStringLiteral("σ gyro.bias.x").toUtf8().size();
  EXPECT_EQ(plain.size(), 12 + names + 3000 * 3 * 8);
  EXPECT_EQ(raw.scalar(QStringLiteral("SELECT points FROM convergence_history")).toInt(), 3000);
  EXPECT_LT(blob.size(), plain.size());

  EXPECT_FALSE(a.storeHistory(*s, History{{QStringLiteral("t"), QStringLiteral("x")}, {1.0, 2.0, 3.0}}));
  EXPECT_EQ(a.lastError(), QStringLiteral("history values are not a whole number of rows"));
  EXPECT_EQ(*a.loadHistory(*s), h);  // the refused store changed nothing
}

TEST_F(ArchiveTest, VerificationsStayWithTheSessionWhoseParametersTheyUsed) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  const auto s = a.createSession(newSession(QStringLiteral("RINS-1")));
  ASSERT_TRUE(s);
  const QString log = dir_.filePath(QStringLiteral("verify.rlog"));
  {
    QFile f(log);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("abc");
  }
  const QString json = QStringLiteral(R"({"format": "rinscal-verify/1"})");
  ASSERT_TRUE(a.storeVerification(*s, log, false, json)) << a.lastError().toStdString();
  const QList<VerificationRecord> v = a.verifications(*s);
  ASSERT_EQ(v.size(), 1);
  EXPECT_EQ(v[0].sessionId, *s);
  EXPECT_FALSE(v[0].passed);
  EXPECT_EQ(v[0].resultJson, json);
  EXPECT_EQ(v[0].logPath, log);
  // SHA-256 of "abc".
  EXPECT_EQ(v[0].logSha256,
            QStringLiteral("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
  EXPECT_EQ(a.audit(1).front().object, QStringLiteral("verification %1").arg(v[0].id));
  ASSERT_TRUE(a.deleteSession(*s));
  EXPECT_TRUE(a.verifications(*s).isEmpty());
}

TEST_F(ArchiveTest, DeleteCascadesAndIsAudited) {
  Archive a;
  a.setActor(QStringLiteral("qe-wu"));
  ASSERT_EQ(a.open(path_), QString());
  const auto keep = a.createSession(newSession(QStringLiteral("RINS-1")));
  const auto s = a.createSession(newSession(QStringLiteral("RINS-1")));
  ASSERT_TRUE(keep && s);
  ASSERT_TRUE(a.addParameterSet(*keep, ParameterKind::Estimate, params()));
  ASSERT_TRUE(a.addParameterSet(*s, ParameterKind::Estimate, params(), true));
  ASSERT_TRUE(a.storeAcceptance(*s, QStringLiteral("{}"), true, QStringLiteral("{}")));
  ASSERT_TRUE(a.storeHistory(*s, History{{QStringLiteral("t")}, {1.0, 2.0}}));

  ASSERT_TRUE(a.deleteSession(*s)) << a.lastError().toStdString();
  EXPECT_FALSE(a.session(*s));
  EXPECT_TRUE(a.parameterSets(*s).isEmpty());
  EXPECT_TRUE(a.acceptanceResults(*s).isEmpty());
  EXPECT_FALSE(a.loadHistory(*s));
  EXPECT_FALSE(a.activeParameterSet(QStringLiteral("RINS-1")));
  EXPECT_EQ(a.parameterSets(*keep).size(), 1);
  const QList<AuditEntry> audit = a.audit();
  ASSERT_FALSE(audit.isEmpty());
  EXPECT_EQ(audit[0].action, QStringLiteral("delete"));
  EXPECT_EQ(audit[0].object, QStringLiteral("session %1").arg(*s));
  EXPECT_EQ(audit[0].who, QStringLiteral("qe-wu"));
  EXPECT_TRUE(audit[0].details.endsWith(QStringLiteral("1 parameter set(s) including the active one")))
      << audit[0].details.toStdString();
  EXPECT_LE(qAbs(audit[0].timeUtc.secsTo(QDateTime::currentDateTimeUtc())), 60);
  // Every change before it is in the trail too: the schema 2 to 8 migrations
  // of the new file, unit, 2 sessions, 2 sets, 1 activation, acceptance, history.
  EXPECT_EQ(audit.size(), 16);

  RawDb raw(path_);
  for (const char* table : {"parameter_sets", "acceptance_results", "convergence_history"})
    EXPECT_EQ(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM %1 WHERE session_id = %2")
                             .arg(QLatin1String(table))
                             .arg(*s))
                  .toInt(),
              0)
        << table;
  EXPECT_FALSE(a.deleteSession(*s));
}

TEST_F(ArchiveTest, HostileTextIsStoredAndReadLiterally) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  const QString evil = QStringLiteral("'); DROP TABLE sessions;--");
  const QString markup = QStringLiteral("<b>&amp; \"quoted\" 100% _x_ \\");
  NewSession ns = newSession(QStringLiteral("RINS-'1'"), evil);
  ns.notes = markup;
  ns.logPath = QStringLiteral("/tmp/it's here.rlog");
  const auto id = a.createSession(ns);
  ASSERT_TRUE(id) << a.lastError().toStdString();
  const auto plain = a.createSession(newSession(QStringLiteral("RINS-2"), QStringLiteral("li")));
  ASSERT_TRUE(plain);
  const std::optional<SessionRecord> s = a.session(*id);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->operatorName, evil);
  EXPECT_EQ(s->notes, markup);
  EXPECT_EQ(s->unitSerial, QStringLiteral("RINS-'1'"));
  EXPECT_EQ(s->logPath, QStringLiteral("/tmp/it's here.rlog"));
  EXPECT_EQ(a.listSessions().size(), 2);  // the table is still there
  // Filter text is literal too: % and _ are not wildcards.
  EXPECT_EQ(a.listSessions({{}, QStringLiteral("DROP TABLE")}).size(), 1);
  EXPECT_EQ(a.listSessions({{}, QStringLiteral("100%")}).size(), 1);
  EXPECT_EQ(a.listSessions({{}, QStringLiteral("%")}).size(), 1);
  EXPECT_EQ(a.listSessions({{}, QStringLiteral("_")}).size(), 1);
  EXPECT_EQ(a.listSessions({{}, QStringLiteral("\\")}).size(), 1);
  EXPECT_EQ(a.listSessions({QStringLiteral("RINS-'1'"), {}}).size(), 1);
  EXPECT_EQ(a.integrityCheck(), QStringLiteral("ok"));
}

TEST_F(ArchiveFileTest, NewerSchemaIsRefusedAndLeftUnchanged) {
  {
    RawDb raw(path_);
    raw.exec(QStringLiteral("CREATE TABLE future (x)"));
    raw.exec(QStringLiteral("PRAGMA user_version = 9"));
  }
  const QByteArray before = fileBytes(path_);
  Archive a;
  EXPECT_EQ(a.open(path_),
            path_ + QStringLiteral(": archive schema version 9 is newer than this program's (8); "
                                   "open it with a newer RINScal. The file was left unchanged."));
  EXPECT_FALSE(a.isOpen());
  EXPECT_EQ(a.lastError(), a.open(path_));
  EXPECT_EQ(fileBytes(path_), before);
  EXPECT_FALSE(QFile::exists(path_ + QStringLiteral("-wal")));
}

TEST_F(ArchiveFileTest, GarbageFileIsRefusedAndLeftUnchanged) {
  QByteArray garbage(8192, '\0');
  std::mt19937 rng(5);
  for (char& c : garbage) c = static_cast<char>(rng());
  {
    QFile f(path_);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(garbage);
  }
  Archive a;
  EXPECT_EQ(
      a.open(path_),
      path_ + QStringLiteral(": not an SQLite database (no SQLite header); the file was left unchanged"));
  EXPECT_EQ(fileBytes(path_), garbage);
}

TEST_F(ArchiveFileTest, DamagedDatabaseIsRefusedAndLeftUnchanged) {
  {
    Archive a;
    ASSERT_EQ(a.open(path_), QString());
    for (int i = 0; i < 50; ++i) ASSERT_TRUE(a.createSession(newSession(QStringLiteral("RINS-%1").arg(i))));
  }  // closing the last connection checkpoints the WAL into the file
  QByteArray bytes = fileBytes(path_);
  ASSERT_GE(bytes.size(), 3 * 4096);
  for (int i = 0; i < 64; ++i) bytes[2 * 4096 + i] = '\x5a';  // the b-tree header of page 3
  {
    QFile f(path_);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes);
  }
  Archive a;
  const QString error = a.open(path_);
  EXPECT_TRUE(error.startsWith(path_ + QStringLiteral(": damaged"))) << error.toStdString();
  EXPECT_TRUE(error.endsWith(QStringLiteral("the file was left unchanged"))) << error.toStdString();
  EXPECT_EQ(fileBytes(path_), bytes);
}

// Schema version 1 as released: the fixture is the DDL of that release, kept
// here verbatim so that a change to the migration code cannot change it.
TEST_F(ArchiveFileTest, Version1ArchiveIsMigratedWithItsData) {
  {
    RawDb raw(path_);
    for (const char* sql :
         {"CREATE TABLE units (id INTEGER PRIMARY KEY, serial TEXT NOT NULL UNIQUE,"
          " model TEXT NOT NULL DEFAULT '', notes TEXT NOT NULL DEFAULT '')",
          "CREATE TABLE sessions (id INTEGER PRIMARY KEY, unit_id INTEGER NOT NULL REFERENCES units(id),"
          " operator TEXT NOT NULL, started_utc TEXT NOT NULL, ended_utc TEXT,"
          " source TEXT NOT NULL CHECK (source IN ('device', 'log', 'simulation')),"
          " log_path TEXT NOT NULL DEFAULT '', log_sha256 TEXT NOT NULL DEFAULT '',"
          " path_json TEXT NOT NULL DEFAULT '', settings_json TEXT NOT NULL DEFAULT '',"
          " state TEXT NOT NULL CHECK (state IN ('recording', 'complete', 'aborted', 'failed')),"
          " software_version TEXT NOT NULL DEFAULT '', notes TEXT NOT NULL DEFAULT '')",
          "CREATE TABLE parameter_sets (id INTEGER PRIMARY KEY,"
          " session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,"
          " kind TEXT NOT NULL CHECK (kind IN ('estimate', 'reference', 'truth', 'imported')),"
          " params_json TEXT NOT NULL, created_utc TEXT NOT NULL,"
          " active INTEGER NOT NULL DEFAULT 0 CHECK (active IN (0, 1)))",
          "CREATE TABLE acceptance_results (id INTEGER PRIMARY KEY,"
          " session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,"
          " limits_json TEXT NOT NULL, verdict TEXT NOT NULL CHECK (verdict IN ('pass', 'fail')),"
          " parameters_json TEXT NOT NULL, created_utc TEXT NOT NULL)",
          "CREATE TABLE convergence_history (session_id INTEGER PRIMARY KEY"
          " REFERENCES sessions(id) ON DELETE CASCADE, data BLOB NOT NULL, points INTEGER NOT NULL)",
          "INSERT INTO units VALUES (1, 'RINS-7', 'dual-axis', '')",
          "INSERT INTO sessions VALUES (10, 1, 'li', '2025-03-01T08:00:00.000Z', '2025-03-01T08:40:00.000Z',"
          " 'log', '/data/a.rlog', 'abc', '{}', '{}', 'complete', '0.0.9', 'old session')",
          "INSERT INTO sessions VALUES (11, 1, 'li', '2025-04-01T08:00:00.000Z', NULL,"
          " 'device', '', '', '{}', '{}', 'aborted', '0.0.9', '')",
          // Version 1 did not enforce one active set per unit, and this file has two.
          "INSERT INTO parameter_sets VALUES (100, 10, 'estimate', '{}', '2025-03-01T08:40:00.000Z', 1)",
          "INSERT INTO parameter_sets VALUES (101, 11, 'estimate', '{}', '2025-04-01T08:40:00.000Z', 1)",
          "INSERT INTO acceptance_results VALUES (5, 10, '{}', 'pass', '{}', '2025-03-01T08:41:00.000Z')",
          "PRAGMA user_version = 1"})
      raw.exec(QString::fromLatin1(sql));
  }
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  EXPECT_EQ(a.schemaVersion(), 8);
  EXPECT_TRUE(a.verifications(10).isEmpty());  // version 4 table, empty for old sessions
  const std::optional<SessionRecord> s = a.session(10);
  EXPECT_EQ(s->endReason, QString());  // version 3 column, empty for old sessions
  ASSERT_TRUE(s);
  EXPECT_EQ(s->unitSerial, QStringLiteral("RINS-7"));
  EXPECT_EQ(s->notes, QStringLiteral("old session"));
  EXPECT_EQ(s->endedUtc, QDateTime(QDate(2025, 3, 1), QTime(8, 40), Qt::UTC));
  EXPECT_EQ(s->logSha256, QStringLiteral("abc"));
  EXPECT_EQ(a.session(11)->state, SessionState::Aborted);
  EXPECT_EQ(a.acceptanceResults(10).size(), 1);
  // Parameter sets got their unit; of the two active sets the newest stays active.
  ASSERT_EQ(a.parameterSets(10).size(), 1);
  EXPECT_EQ(a.parameterSets(10)[0].unitSerial, QStringLiteral("RINS-7"));
  EXPECT_FALSE(a.parameterSets(10)[0].active);
  EXPECT_EQ(a.activeParameterSet(QStringLiteral("RINS-7"))->id, 101);
  ASSERT_TRUE(a.activateParameterSet(100));
  EXPECT_EQ(a.activeParameterSet(QStringLiteral("RINS-7"))->id, 100);
  // Old sessions got distinct uids (schema 5) and no station.
  EXPECT_EQ(s->uid.size(), 32);
  EXPECT_NE(s->uid, a.session(11)->uid);
  EXPECT_EQ(s->station, QString());
  // Schema 6: old sessions have no temperature (NULL, read as not known).
  EXPECT_FALSE(s->temperature.known());
  EXPECT_TRUE(std::isnan(s->temperature.mean_c) && std::isnan(s->temperature.rate_c_per_h));
  RawDb raw(path_);
  EXPECT_TRUE(raw.scalar(QStringLiteral("SELECT temperature_mean_c FROM sessions WHERE id = 10")).isNull());
  // Schema 8: old sessions have no station record, build or hashes of limits and settings.
  EXPECT_EQ(s->stationJson, QString());
  EXPECT_EQ(s->softwareBuild, QString());
  EXPECT_EQ(s->limitsSha256, QString());
  EXPECT_EQ(s->settingsSha256, QString());
  const QList<AuditEntry> audit = a.audit();
  ASSERT_EQ(audit.size(), 8);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(audit[7 - i].action, QStringLiteral("migrate"));
    EXPECT_EQ(audit[7 - i].object, QStringLiteral("schema %1").arg(i + 2));
  }
  EXPECT_EQ(a.integrityCheck(), QStringLiteral("ok"));
  // A second open finds nothing to do.
  a.close();
  ASSERT_EQ(a.open(path_), QString());
  EXPECT_EQ(a.audit().size(), 8);
}

TEST_F(ArchiveTest, ReaderThreadNeverSeesALockWhileAWriterCommits) {
  {
    Archive a;
    ASSERT_EQ(a.open(path_), QString());
  }
  constexpr int kCommits = 200;
  std::atomic<bool> done{false}, readerOpen{false};
  QString writerError, readerError;
  int reads = 0, lastSeen = 0;
  qint64 writerMs = 0;
  std::thread writer([&] {
    Archive a;
    writerError = a.open(path_);
    while (!readerOpen) std::this_thread::yield();  // so that the reads overlap the commits
    QElapsedTimer timer;
    timer.start();
    for (int i = 0; i < kCommits && writerError.isEmpty(); ++i) {
      const auto id = a.createSession(newSession(QStringLiteral("RINS-%1").arg(i % 3)));
      if (!id) writerError = a.lastError();
    }
    writerMs = timer.elapsed();
    done = true;
  });
  std::thread reader([&] {
    Archive a;
    readerError = a.open(path_);
    readerOpen = true;
    while (readerError.isEmpty() && !done) {
      const QList<SessionRecord> list = a.listSessions();
      if (!a.lastError().isEmpty()) readerError = a.lastError();
      if (list.size() < lastSeen) readerError = QStringLiteral("a commit disappeared");
      lastSeen = list.size();
      if (!list.isEmpty() && !a.session(list.front().id)) readerError = a.lastError();
      ++reads;
    }
  });
  writer.join();
  reader.join();
  EXPECT_EQ(writerError, QString());
  EXPECT_EQ(readerError, QString());
  EXPECT_GT(reads, 10);
  // The load is bounded by its count; how long it takes is not asserted
  // (timing belongs in benchmarks on this noisy machine), only printed.
  std::printf("200 commits with a concurrent reader: %lld ms, %d reads\n", static_cast<long long>(writerMs),
              reads);
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  EXPECT_EQ(a.listSessions().size(), kCommits);
}

// A station's file pushed into the archive under test: every row of every
// finished session arrives with its times, uid and station; a second push
// copies nothing; the newest active set stays active.
TEST_F(ArchiveTest, PushCopiesEachFinishedSessionOnceWithAllItHolds) {
  const QString stationPath = dir_.filePath(QStringLiteral("station.sqlite"));
  Archive station;
  station.setStation(QStringLiteral("bench-3"));
  ASSERT_EQ(station.open(stationPath), QString());
  const auto old = station.createSession(newSession(QStringLiteral("RINS-1")));
  const auto recent = station.createSession(newSession(QStringLiteral("RINS-1")));
  const auto open = station.createSession(newSession(QStringLiteral("RINS-2")));
  ASSERT_TRUE(old && recent && open);
  ASSERT_TRUE(station.addParameterSet(*old, ParameterKind::Estimate, params(0.01), true));
  ASSERT_TRUE(station.addParameterSet(*recent, ParameterKind::Truth, params(0.5)));
  ASSERT_TRUE(station.addParameterSet(*recent, ParameterKind::Estimate, params(0.02), true));
  ASSERT_TRUE(
      station.storeAcceptance(*recent, QStringLiteral("{\"l\": 1}"), true, QStringLiteral("{\"p\": 2}")));
  ASSERT_TRUE(station.storeVerification(*recent, QString(), false, QStringLiteral("{\"v\": 3}")));
  History h{{QStringLiteral("t_s"), QStringLiteral("x")}, {0.0, 1.5, 0.1, -2.25}};
  ASSERT_TRUE(station.storeHistory(*recent, h));
  ASSERT_TRUE(station.storeTemperature(*recent, temperature(21.5)));
  ASSERT_TRUE(station.finishSession(*old, SessionState::Complete));
  ASSERT_TRUE(station.finishSession(*recent, SessionState::Aborted, QStringLiteral("it's done")));

  Archive lab;
  ASSERT_EQ(lab.open(path_), QString());
  QList<qint64> seen;
  const PushReport first = pushSessions(station, lab, [&](const PushedSession& p) { seen << p.fromId; });
  EXPECT_EQ(first.error, QString());
  EXPECT_EQ(seen, (QList<qint64>{*old, *recent}));  // oldest first
  ASSERT_EQ(first.copied.size(), 2);
  EXPECT_EQ(first.alreadyThere, 0);
  ASSERT_EQ(first.stillRecording.size(), 1);
  EXPECT_EQ(first.stillRecording[0].id, *open);

  const SessionRecord from = *station.session(*recent);
  const std::optional<SessionBundle> to = lab.bundle(first.copied[1].toId);
  ASSERT_TRUE(to) << lab.lastError().toStdString();
  EXPECT_EQ(to->session.uid, from.uid);
  EXPECT_EQ(to->session.station, QStringLiteral("bench-3"));
  EXPECT_EQ(to->session.startedUtc, from.startedUtc);
  EXPECT_EQ(to->session.endedUtc, from.endedUtc);
  EXPECT_EQ(to->session.state, SessionState::Aborted);
  EXPECT_EQ(to->session.endReason, QStringLiteral("it's done"));
  EXPECT_EQ(to->session.operatorName, from.operatorName);
  EXPECT_EQ(to->session.settingsJson, from.settingsJson);
  ASSERT_EQ(to->parameterSets.size(), 2);
  EXPECT_EQ(to->parameterSets[0].kind, ParameterKind::Truth);
  EXPECT_EQ(to->parameterSets[1].parameters(), params(0.02));
  EXPECT_EQ(to->parameterSets[1].createdUtc, station.parameterSets(*recent)[1].createdUtc);
  ASSERT_EQ(to->acceptance.size(), 1);
  EXPECT_EQ(to->acceptance[0].perParameterJson, QStringLiteral("{\"p\": 2}"));
  ASSERT_EQ(to->verifications.size(), 1);
  EXPECT_EQ(to->verifications[0].resultJson, QStringLiteral("{\"v\": 3}"));
  EXPECT_EQ(to->history, h);
  expectTemperature(to->session.temperature, temperature(21.5));
  EXPECT_FALSE(lab.session(first.copied[0].toId)->temperature.known());
  // The station's active set is the newest: active here too.
  EXPECT_FALSE(first.copied[0].activated && lab.parameterSets(first.copied[0].toId)[0].active);
  EXPECT_TRUE(first.copied[1].activated);
  EXPECT_EQ(lab.activeParameterSet(QStringLiteral("RINS-1"))->parameters(), params(0.02));
  EXPECT_EQ(lab.audit(2)[1].action, QStringLiteral("push"));
  EXPECT_EQ(lab.audit(2)[0].action, QStringLiteral("activate"));

  const PushReport second = pushSessions(station, lab);
  EXPECT_EQ(second.error, QString());
  EXPECT_TRUE(second.copied.isEmpty());
  EXPECT_EQ(second.alreadyThere, 2);
  EXPECT_EQ(lab.listSessions().size(), 2);

  // A newer calibration archived at the lab stays active when an older one
  // of the station arrives later.
  const auto labSession = lab.createSession(newSession(QStringLiteral("RINS-2")));
  ASSERT_TRUE(labSession);
  ASSERT_TRUE(lab.addParameterSet(*labSession, ParameterKind::Estimate, params(0.07), true));
  ASSERT_TRUE(station.addParameterSet(*open, ParameterKind::Estimate, params(0.03)));
  RawDb raw(stationPath);  // the station's set predates the lab's
  raw.exec(QStringLiteral("UPDATE parameter_sets SET created_utc = '2020-01-01T00:00:00.000Z', active = 1"
                          " WHERE session_id = %1")
               .arg(*open));
  ASSERT_TRUE(station.finishSession(*open, SessionState::Complete));
  const PushReport third = pushSessions(station, lab);
  ASSERT_EQ(third.copied.size(), 1);
  EXPECT_FALSE(third.copied[0].activated);
  EXPECT_EQ(lab.activeParameterSet(QStringLiteral("RINS-2"))->parameters(), params(0.07));
}

// The session list a page at a time, as the archive browser reads it: every
// session once, in listSessions' order, for every filter. Start times are
// shared by three sessions each (the id breaks the tie) and given in an order
// unlike the ids', so neither alone would pass for the order.
TEST_F(ArchiveTest, PagesListEverySessionOnceInOrder) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  constexpr int kSessions = 37;
  std::vector<int> slot(kSessions);
  for (int i = 0; i < kSessions; ++i) slot[i] = i;
  std::shuffle(slot.begin(), slot.end(), std::mt19937(5));
  const QDateTime base(QDate(2026, 3, 1), QTime(8, 0), Qt::UTC);
  struct Made {
    qint64 id;
    QDateTime started;
    QString unit, op;
  };
  std::vector<Made> made;
  for (int i = 0; i < kSessions; ++i) {
    NewSession s = newSession(i % 3 == 0 ? QStringLiteral("RINS-A") : QStringLiteral("RINS-B"),
                              QStringLiteral("op-%1").arg(i % 4));
    s.startedUtc = base.addSecs(60 * (slot[i] / 3));
    const auto id = a.createSession(s);
    ASSERT_TRUE(id) << a.lastError().toStdString();
    if (i % 5 != 0) {
      ASSERT_TRUE(a.storeAcceptance(*id, QStringLiteral("{}"), i % 2 == 0, QStringLiteral("{}")));
    }
    made.push_back({*id, s.startedUtc, s.unitSerial, s.operatorName});
  }
  // The order worked out here: newest start first, then the larger id.
  std::sort(made.begin(), made.end(), [](const Made& x, const Made& y) {
    return x.started != y.started ? x.started > y.started : x.id > y.id;
  });
  for (const SessionFilter& filter : {SessionFilter{}, SessionFilter{QStringLiteral("RINS-A"), {}},
                                      SessionFilter{{}, QStringLiteral("op-1")},
                                      SessionFilter{QStringLiteral("RINS-B"), QStringLiteral("op-2")}}) {
    QList<qint64> want;
    for (const Made& m : made)
      if ((filter.unitSerial.isEmpty() || m.unit == filter.unitSerial) &&
          (filter.text.isEmpty() || m.op == filter.text))
        want << m.id;
    ASSERT_FALSE(want.isEmpty());
    for (const int limit : {1, 5, 100}) {
      QList<qint64> paged;
      std::optional<SessionCursor> after;
      for (int pages = 0;; ++pages) {
        ASSERT_LE(pages, kSessions + 1) << "the pages never end";
        const QList<SessionRecord> page = a.listSessions(filter, after, limit);
        ASSERT_EQ(a.lastError(), QString());
        ASSERT_LE(page.size(), limit);
        for (const SessionRecord& r : page) paged << r.id;
        if (page.size() < limit) break;
        after = SessionCursor{page.constLast().startedUtc, page.constLast().id};
      }
      EXPECT_EQ(paged, want) << "unit " << filter.unitSerial.toStdString() << ", text "
                             << filter.text.toStdString() << ", pages of " << limit;
      EXPECT_EQ(QSet<qint64>(paged.begin(), paged.end()).size(), paged.size());  // no session twice
    }
    QList<qint64> listed;
    for (const SessionRecord& r : a.listSessions(filter)) listed << r.id;
    EXPECT_EQ(listed, want);
  }
  // A page's verdicts in one read: the sessions that have one, each with the verdict stored.
  QList<qint64> ids;
  for (const SessionRecord& r : a.listSessions({}, std::nullopt, 20)) ids << r.id;
  const QList<AcceptanceRecord> verdicts = a.acceptanceResults(ids);
  int expected = 0;
  for (int i = 0; i < kSessions; ++i) {
    const qint64 id = i + 1;  // ids follow the order of creation in both databases
    if (!ids.contains(id) || i % 5 == 0) continue;
    ++expected;
    const auto v = std::find_if(verdicts.begin(), verdicts.end(),
                                [&](const AcceptanceRecord& r) { return r.sessionId == id; });
    ASSERT_NE(v, verdicts.end()) << id;
    EXPECT_EQ(v->passed, i % 2 == 0);
  }
  EXPECT_EQ(verdicts.size(), expected);
  EXPECT_TRUE(a.acceptanceResults(QList<qint64>{}).isEmpty());
  EXPECT_EQ(a.lastError(), QString());
}

// An archive of schema 7 as released, made from a new one by undoing step 8
// (steps 1 to 7 are unchanged since their release): its columns dropped, its
// audit row deleted.
void undoSchema8(RawDb& raw) {
  for (const char* column : {"station_json", "software_build", "limits_sha256", "settings_sha256"})
    raw.exec(QStringLiteral("ALTER TABLE sessions DROP COLUMN %1").arg(QLatin1String(column)));
  raw.exec(QStringLiteral("DELETE FROM audit WHERE object = 'schema 8'"));
  raw.exec(!test::pgServer().isEmpty() ? QStringLiteral("DELETE FROM schema_version WHERE version = 8")
                                       : QStringLiteral("PRAGMA user_version = 7"));
}

// Schema 7 adds indexes only; an archive of schema 6 as released gets them on
// its first open, with its sessions. The schema-6 archive is made from a new
// one by undoing steps 8 and 7 (steps 1 to 6 are unchanged since their release).
TEST_F(ArchiveTest, Schema6ArchiveGetsTheIndexesOfSchema7) {
  {
    Archive a;
    ASSERT_EQ(a.open(path_), QString());
    for (int i = 0; i < 3; ++i) {
      const auto id = a.createSession(newSession(QStringLiteral("RINS-6")));
      ASSERT_TRUE(id);
      ASSERT_TRUE(a.storeAcceptance(*id, QStringLiteral("{}"), true, QStringLiteral("{}")));
    }
  }
  const bool server = !test::pgServer().isEmpty();
  {
    RawDb raw(path_);
    undoSchema8(raw);
    for (const char* sql :
         {"DROP INDEX sessions_by_time", "DROP INDEX acceptance_results_by_session",
          "DROP INDEX sessions_by_unit", "CREATE INDEX sessions_by_unit ON sessions(unit_id, started_utc)",
          "DELETE FROM audit WHERE object = 'schema 7'"})
      raw.exec(QString::fromLatin1(sql));
    raw.exec(server ? QStringLiteral("DELETE FROM schema_version WHERE version = 7")
                    : QStringLiteral("PRAGMA user_version = 6"));
  }
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  EXPECT_EQ(a.schemaVersion(), 8);
  EXPECT_EQ(a.listSessions({QStringLiteral("RINS-6"), {}}).size(), 3);
  EXPECT_EQ(a.acceptanceResults(a.listSessions().first().id).size(), 1);
  const QList<AuditEntry> audit = a.audit(2);
  ASSERT_EQ(audit.size(), 2);
  EXPECT_EQ(audit[1].action, QStringLiteral("migrate"));
  EXPECT_EQ(audit[1].object, QStringLiteral("schema 7"));
  EXPECT_EQ(audit[0].object, QStringLiteral("schema 8"));
  RawDb raw(path_);
  const QString indexes =
      server ? QStringLiteral(
                   "SELECT string_agg(indexdef, '; ' ORDER BY indexname) FROM pg_indexes WHERE indexname"
                   " IN ('sessions_by_time', 'sessions_by_unit', 'acceptance_results_by_session')")
             : QStringLiteral(
                   "SELECT group_concat(sql, '; ') FROM (SELECT sql FROM sqlite_master WHERE name"
                   " IN ('sessions_by_time', 'sessions_by_unit', 'acceptance_results_by_session')"
                   " ORDER BY name)");
  // PostgreSQL words it "ON public.sessions USING btree (started_utc, id)".
  const QString defs = raw.scalar(indexes)
                           .toString()
                           .remove(QLatin1Char(' '))
                           .remove(QStringLiteral("public."))
                           .remove(QStringLiteral("USINGbtree"));
  EXPECT_TRUE(defs.contains(QStringLiteral("acceptance_results(session_id)"))) << defs.toStdString();
  EXPECT_TRUE(defs.contains(QStringLiteral("sessions(started_utc,id)"))) << defs.toStdString();
  EXPECT_TRUE(defs.contains(QStringLiteral("sessions(unit_id,started_utc,id)"))) << defs.toStdString();
}

namespace {

const char* const kStationJson = R"({"format": "rinscal-station/1", "gimbal": {"make": "Acutronic"}})";

QString sha256(const QByteArray& bytes) {
  return QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
}

// A session with its traceability (schema 8): the station record, the build,
// the limits and the settings; the hashes are those of the texts' UTF-8.
NewSession tracedSession(const QString& unit) {
  NewSession ns = newSession(unit);
  ns.stationJson = QString::fromLatin1(kStationJson);
  ns.softwareBuild = QStringLiteral("GNU 12.2.0, Release");
  ns.limitsJson = QStringLiteral(R"({"format": "rinscal-limits/1", "name": "lab \u00b5"})");
  return ns;
}

}  // namespace

TEST_F(ArchiveTest, SessionKeepsItsStationBuildAndHashes) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  const NewSession ns = tracedSession(QStringLiteral("RINS-8"));
  const auto id = a.createSession(ns);
  ASSERT_TRUE(id) << a.lastError().toStdString();
  const std::optional<SessionRecord> s = a.session(*id);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->stationJson, QString::fromLatin1(kStationJson));
  EXPECT_EQ(s->softwareBuild, QStringLiteral("GNU 12.2.0, Release"));
  EXPECT_EQ(s->limitsSha256, sha256(ns.limitsJson.toUtf8()));
  EXPECT_EQ(s->settingsSha256, sha256(QByteArrayLiteral(R"({"rounds": 2})")));
  // The hash of "" is not recorded: no limits given is not the limits "".
  const auto bare = a.createSession(newSession(QStringLiteral("RINS-8")));
  ASSERT_TRUE(bare);
  EXPECT_EQ(a.session(*bare)->limitsSha256, QString());
  EXPECT_EQ(a.session(*bare)->stationJson, QString());
  // Pushed to another archive with the session.
  QTemporaryDir other;
  Archive lab;
  ASSERT_EQ(lab.open(other.filePath(QStringLiteral("lab.sqlite"))), QString());
  ASSERT_TRUE(a.finishSession(*id, SessionState::Complete));
  const std::optional<SessionBundle> b = a.bundle(*id);
  ASSERT_TRUE(b);
  const auto copied = lab.importSession(*b);
  ASSERT_TRUE(copied && copied->copied) << lab.lastError().toStdString();
  const std::optional<SessionRecord> there = lab.session(copied->id);
  ASSERT_TRUE(there);
  EXPECT_EQ(there->stationJson, s->stationJson);
  EXPECT_EQ(there->softwareBuild, s->softwareBuild);
  EXPECT_EQ(there->limitsSha256, s->limitsSha256);
  EXPECT_EQ(there->settingsSha256, s->settingsSha256);
}

// An archive of schema 7 with sessions gets the columns of schema 8 on its
// first open: its sessions whole, their new fields empty (not recorded), and
// new sessions traced.
TEST_F(ArchiveTest, Schema7ArchiveIsMigratedTo8WithItsSessions) {
  qint64 old = 0;
  {
    Archive a;
    ASSERT_EQ(a.open(path_), QString());
    const auto id = a.createSession(tracedSession(QStringLiteral("RINS-7")));
    ASSERT_TRUE(id);
    ASSERT_TRUE(a.storeAcceptance(*id, QStringLiteral("{}"), true, QStringLiteral("{}")));
    ASSERT_TRUE(a.finishSession(*id, SessionState::Complete));
    old = *id;
  }
  {
    RawDb raw(path_);
    undoSchema8(raw);
  }
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  EXPECT_EQ(a.schemaVersion(), 8);
  const std::optional<SessionRecord> s = a.session(old);
  ASSERT_TRUE(s) << a.lastError().toStdString();
  EXPECT_EQ(s->unitSerial, QStringLiteral("RINS-7"));
  EXPECT_EQ(s->state, SessionState::Complete);
  EXPECT_EQ(s->settingsJson, QStringLiteral(R"({"rounds": 2})"));
  EXPECT_EQ(a.acceptanceResults(old).size(), 1);
  EXPECT_EQ(s->stationJson, QString());
  EXPECT_EQ(s->softwareBuild, QString());
  EXPECT_EQ(s->limitsSha256, QString());
  EXPECT_EQ(s->settingsSha256, QString());
  const QList<AuditEntry> audit = a.audit(1);
  ASSERT_EQ(audit.size(), 1);
  EXPECT_EQ(audit[0].action, QStringLiteral("migrate"));
  EXPECT_EQ(audit[0].object, QStringLiteral("schema 8"));
  const auto traced = a.createSession(tracedSession(QStringLiteral("RINS-7")));
  ASSERT_TRUE(traced);
  EXPECT_EQ(a.session(*traced)->stationJson, QString::fromLatin1(kStationJson));
  EXPECT_EQ(a.integrityCheck(), QStringLiteral("ok"));
}
