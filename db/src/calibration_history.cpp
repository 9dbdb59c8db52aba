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
  for (const char* sensor : {"gyro", "accel"})
    for (const char* axis : {"x", "y", "z"})
      states << QStringLiteral("temperature.%1.bias.%2").arg(QLatin1String(sensor), QLatin1String(axis));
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
  // By name, so that a history stored before the delay state (39 states,
  // without timing.accel_delay) or before the bias-temperature states still
  // reads: those states at 0, not estimated.
  const QStringList want = columnNames();
  std::vector<int> at(static_cast<std::size_t>(want.size()));
  for (int c = 0; c < want.size(); ++c) {
    at[static_cast<std::size_t>(c)] = static_cast<int>(table.columns.indexOf(want[c]));
    if (at[static_cast<std::size_t>(c)] < 0 && !want[c].endsWith(QLatin1String(".timing.accel_delay")) &&
        !want[c].contains(QLatin1String(".temperature.")))
      return {};
  }
  std::vector<HistoryPoint> out;
  const std::size_t width = static_cast<std::size_t>(table.columns.size());
  out.reserve(static_cast<std::size_t>(table.rows()));
  for (int r = 0; r < table.rows(); ++r) {
    const double* row = table.values.data() + static_cast<std::size_t>(r) * width;
    const auto value = [&](int c) {
      const int i = at[static_cast<std::size_t>(c)];
      return i < 0 ? 0.0 : row[i];
    };
    HistoryPoint p;
    p.t_s = value(0);
    p.pass = static_cast<int>(value(1));
    p.direction = value(2) != 0.0 ? TimeDirection::Reverse : TimeDirection::Forward;
    for (int k = 0; k < kNumStates; ++k) {
      p.estimate[k] = value(3 + k);
      p.sigma[k] = value(3 + kNumStates + k);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace rinscal::db
