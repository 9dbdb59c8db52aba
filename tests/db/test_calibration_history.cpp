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

// An archive written before the delay state holds 39-state histories: they
// read by column name, every value in its place and the delay at 0.
TEST(CalibrationHistory, AHistoryOfThe39StatesReadsWithTheDelayAtZero) {
  std::vector<HistoryPoint> points(2);
  for (int i = 0; i < 2; ++i) {
    points[i].t_s = 10.0 * i;
    points[i].estimate = StateVector::LinSpaced(kNumStates, 1.0 + i, 2.0 + i);
    points[i].sigma = StateVector::Constant(0.5 + i);
  }
  const db::History full = db::historyTable(points);
  db::History old;
  const int width = static_cast<int>(full.columns.size());
  std::vector<int> kept;
  for (int c = 0; c < width; ++c)
    if (!full.columns[c].endsWith(QLatin1String("timing.accel_delay"))) kept.push_back(c);
  ASSERT_EQ(static_cast<int>(kept.size()), width - 2);
  for (int c : kept) old.columns << full.columns[c];
  for (int r = 0; r < full.rows(); ++r)
    for (int c : kept) old.values.push_back(full.values[static_cast<std::size_t>(r * width + c)]);

  const std::vector<HistoryPoint> back = db::historyPoints(old);
  ASSERT_EQ(back.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(back[i].t_s, points[i].t_s);
    for (int k = 0; k < kNumStates; ++k) {
      if (k == idx::ACCEL_DELAY) continue;
      EXPECT_EQ(back[i].estimate[k], points[i].estimate[k]) << k;
      EXPECT_EQ(back[i].sigma[k], points[i].sigma[k]) << k;
    }
    EXPECT_EQ(back[i].estimate[idx::ACCEL_DELAY], 0.0);
    EXPECT_EQ(back[i].sigma[idx::ACCEL_DELAY], 0.0);
  }
  // A 39-state history missing another state is not one of ours.
  old.columns.removeAt(5);
  EXPECT_TRUE(db::historyPoints(old).empty());
}
