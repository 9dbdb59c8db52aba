#include <gtest/gtest.h>

#include <QTemporaryDir>

#include "rinscal/db/calibration_history.h"

using namespace rinscal;

TEST(CalibrationHistory, RoundTripsThroughTheArchiveBitForBit) {
  std::vector<HistoryPoint> points(5);
  for (int i = 0; i < 5; ++i) {
    points[i].t_s = 1800.0 - 0.5 * i;
    points[i].pass = i / 3;
    points[i].direction = i < 3 ? TimeDirection::Reverse : TimeDirection::Forward;
    points[i].estimate = StateVector::LinSpaced(kNumStates, -1e-5 * i, 3e-3);
    points[i].sigma = StateVector::Constant(1e-7 * (i + 1));
  }
  const db::History table = db::historyTable(points);
  ASSERT_EQ(table.columns.size(), 3 + 2 * kNumStates);
  EXPECT_EQ(table.columns[3 + idx::GYRO_BIAS], QStringLiteral("x.gyro.bias.x"));
  EXPECT_EQ(table.rows(), 5);

  QTemporaryDir dir;
  db::Archive a;
  ASSERT_EQ(a.open(dir.filePath(QStringLiteral("a.sqlite"))), QString());
  db::NewSession ns;
  ns.unitSerial = QStringLiteral("RINS-1");
  ns.source = db::SessionSource::Simulation;
  const auto id = a.createSession(ns);
  ASSERT_TRUE(id);
  ASSERT_TRUE(a.storeHistory(*id, table));
  const auto back = a.loadHistory(*id);
  ASSERT_TRUE(back);
  const std::vector<HistoryPoint> again = db::historyPoints(*back);
  ASSERT_EQ(again.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(again[i].t_s, points[i].t_s);
    EXPECT_EQ(again[i].pass, points[i].pass);
    EXPECT_EQ(again[i].direction, points[i].direction);
    EXPECT_EQ(again[i].estimate, points[i].estimate);
    EXPECT_EQ(again[i].sigma, points[i].sigma);
  }
}

TEST(CalibrationHistory, ForeignTableGivesNoPoints) {
  db::History other;
  other.columns = QStringList{QStringLiteral("t"), QStringLiteral("x")};
  other.values = {1.0, 2.0};
  EXPECT_TRUE(db::historyPoints(other).empty());
}
