// The fleet as archived (db::loadFleet): each unit by its latest accepted
// session with a sigma, found across pages of the session list, on SQLite and
// PostgreSQL (archive_backend.h).
#include <gtest/gtest.h>

#include <QTemporaryDir>

#include "archive_backend.h"
#include "qt_print.h"
#include "rinscal/db/fleet.h"

using namespace rinscal::db;

namespace {

class FleetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    path_ = test::newArchiveLocation(dir_);
  }
  QTemporaryDir dir_;
  QString path_;
};

// Every parameter x (SI), its sigma 1; without a sigma when sigma is false.
rinscal::ParameterSet set(double x, bool sigma = true) {
  rinscal::ParameterSet p;
  p.value = rinscal::ImuErrors::from_vector(rinscal::CalibVector::Constant(x));
  if (sigma) p.sigma = rinscal::ImuErrors::from_vector(rinscal::CalibVector::Constant(1.0));
  return p;
}

}  // namespace

TEST_F(FleetTest, EachUnitByItsLatestAcceptedSessionWithASigmaAcrossPages) {
  Archive a;
  ASSERT_EQ(a.open(path_), QString());
  QDateTime t(QDate(2026, 6, 1), QTime(8, 0), Qt::UTC);
  const auto session = [&](const QString& unit, std::optional<rinscal::ParameterSet> estimate,
                           std::optional<bool> passed) -> qint64 {
    NewSession s;
    s.unitSerial = unit;
    s.startedUtc = t = t.addSecs(60);
    const std::optional<qint64> id = a.createSession(s);
    EXPECT_TRUE(id);
    if (!id) return 0;
    if (estimate) {
      EXPECT_TRUE(a.addParameterSet(*id, ParameterKind::Estimate, *estimate));
    }
    if (passed) {
      EXPECT_TRUE(a.storeAcceptance(*id, QStringLiteral("{}"), *passed, QStringLiteral("{}")));
    }
    EXPECT_TRUE(a.finishSession(*id, SessionState::Complete));
    return *id;
  };
  ASSERT_TRUE(a.ensureUnit(QStringLiteral("A-1"), QStringLiteral("RINS-A")));
  ASSERT_TRUE(a.ensureUnit(QStringLiteral("B-1"), QStringLiteral("RINS-B")));
  ASSERT_TRUE(a.ensureUnit(QStringLiteral("D-1"), QStringLiteral("RINS-A")));  // no session
  // accepted, then a rejected one; 510 sessions of C-1 after them put
  // A-1's on the second page. B-1: accepted, accepted without a sigma, then
  // accepted but with its verdict revised to rejected (the last one counts).
  const qint64 a1 = session(QStringLiteral("A-1"), set(1.0), true);
  session(QStringLiteral("A-1"), set(50.0), false);
  for (int i = 0; i < 510; ++i) {
    NewSession s;
    s.unitSerial = QStringLiteral("C-1");
    s.startedUtc = t = t.addSecs(60);
    ASSERT_TRUE(a.createSession(s));  // still recording: never counted
  }
  const qint64 b1 = session(QStringLiteral("B-1"), set(2.0), true);
  session(QStringLiteral("B-1"), set(60.0, false), true);
  const qint64 revised = session(QStringLiteral("B-1"), set(70.0), true);
  ASSERT_TRUE(a.storeAcceptance(revised, QStringLiteral("{}"), false, QStringLiteral("{}")));

  QString why;
  const std::optional<ArchivedFleet> f = loadFleet(a, std::nullopt, &why);
  ASSERT_TRUE(f) << why.toStdString();
  ASSERT_EQ(f->units.size(), 2);
  EXPECT_EQ(f->units[0].serial, QStringLiteral("A-1"));
  EXPECT_EQ(f->units[0].model, QStringLiteral("RINS-A"));
  EXPECT_EQ(f->sessions[0].id, a1);
  EXPECT_EQ(f->units[1].serial, QStringLiteral("B-1"));
  EXPECT_EQ(f->sessions[1].id, b1);
  ASSERT_EQ(f->fleet.units.size(), 2u);
  EXPECT_EQ(f->fleet.units[0].estimate.value, set(1.0).value);
  EXPECT_EQ(f->fleet.units[1].estimate.value, set(2.0).value);
  QStringList uncounted;
  for (const UnitRecord& u : f->uncounted) uncounted << u.serial;
  EXPECT_EQ(uncounted, (QStringList{QStringLiteral("C-1"), QStringLiteral("D-1")}));

  const std::optional<ArchivedFleet> onlyA = loadFleet(a, QStringLiteral("RINS-A"), &why);
  ASSERT_TRUE(onlyA) << why.toStdString();
  ASSERT_EQ(onlyA->units.size(), 1);
  EXPECT_EQ(onlyA->sessions[0].id, a1);
  ASSERT_EQ(onlyA->uncounted.size(), 1);
  EXPECT_EQ(onlyA->uncounted[0].serial, QStringLiteral("D-1"));

  EXPECT_FALSE(loadFleet(a, QStringLiteral("RINS-Z"), &why));
  EXPECT_EQ(why, QStringLiteral("no unit of model \"RINS-Z\"; the archive's models: (none), RINS-A, RINS-B"));
  EXPECT_EQ(unitModels(a.units()),
            (QStringList{QString(), QStringLiteral("RINS-A"), QStringLiteral("RINS-B")}));
}
