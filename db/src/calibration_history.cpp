#include "rinscal/db/calibration_history.h"

namespace rinscal::db {
namespace {

QStringList columnNames() {
  static const char* nav[idx::CALIB] = {"att.E", "att.N",   "att.U",   "vel.E", "vel.N",
                                        "vel.U", "pos.lat", "pos.lon", "pos.h"};
  QStringList states;
  for (const char* n : nav) states << QString::fromLatin1(n);
  for (const char* n : calib_param_names()) states << QString::fromLatin1(n);
  states << QStringLiteral("timing.accel_delay");
  QStringList cols{QStringLiteral("t_s"), QStringLiteral("pass"), QStringLiteral("reverse")};
  for (const QString& s : states) cols << QStringLiteral("x.") + s;
  for (const QString& s : states) cols << QStringLiteral("sigma.") + s;
  return cols;
}

}  // namespace

History historyTable(const std::vector<HistoryPoint>& points) {
  History h;
  h.columns = columnNames();
  h.values.reserve(points.size() * static_cast<std::size_t>(h.columns.size()));
  for (const HistoryPoint& p : points) {
    h.values.push_back(p.t_s);
    h.values.push_back(p.pass);
    h.values.push_back(p.direction == TimeDirection::Reverse ? 1.0 : 0.0);
    h.values.insert(h.values.end(), p.estimate.data(), p.estimate.data() + kNumStates);
    h.values.insert(h.values.end(), p.sigma.data(), p.sigma.data() + kNumStates);
  }
  return h;
}

std::vector<HistoryPoint> historyPoints(const History& table) {
  std::vector<HistoryPoint> out;
  if (table.columns != columnNames()) return out;
  const std::size_t width = static_cast<std::size_t>(table.columns.size());
  out.reserve(static_cast<std::size_t>(table.rows()));
  for (int r = 0; r < table.rows(); ++r) {
    const double* row = table.values.data() + static_cast<std::size_t>(r) * width;
    HistoryPoint p;
    p.t_s = row[0];
    p.pass = static_cast<int>(row[1]);
    p.direction = row[2] != 0.0 ? TimeDirection::Reverse : TimeDirection::Forward;
    p.estimate = Eigen::Map<const StateVector>(row + 3);
    p.sigma = Eigen::Map<const StateVector>(row + 3 + kNumStates);
    out.push_back(p);
  }
  return out;
}

}  // namespace rinscal::db
