// Child process of the server archive tests (test_archive_server.cpp): a
// station writing into an archive while others do.
//   rinscal_archive_writer sessions ARCHIVE STATION N
//     N finished sessions, alternately of units RINS-A and RINS-B, each with
//     an estimate made active and an acceptance result;
//   rinscal_archive_writer push FROM TO
//     pushSessions(FROM, TO), a line "copied ID" after each commit;
//   rinscal_archive_writer history ARCHIVE UNIT N
//     N finished sessions of UNIT, two weeks apart from 2026-01-01, each
//     estimate drawn around a fixed truth with its stated sigma (1.5 user
//     units for every parameter); the 10th is 40 sigma off in accel.bias.y
//     and the 6th and 18th fail their acceptance;
//   rinscal_archive_writer step ARCHIVE UNIT N
//     as history, every session accepted and none off, but accel.bias.x
//     stepped by 5 sigma from the 9th session on (a control chart's planted
//     step, tests/app/test_control_chart.sh).
// Exits 0, or 1 with the archive's message on stderr.

#include <QCoreApplication>
#include <algorithm>
#include <cstdio>
#include <random>
#include <string>

#include "rinscal/db/archive.h"
#include "rinscal/db/archive_push.h"

using namespace rinscal::db;

namespace {

int failed(const QString& message) {
  std::fprintf(stderr, "%s\n", qPrintable(message));
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  const QStringList args = app.arguments();
  if (args.size() == 5 && args[1] == QLatin1String("sessions")) {
    Archive a;
    a.setStation(args[3]);
    if (const QString e = a.open(args[2]); !e.isEmpty()) return failed(e);
    rinscal::ParameterSet set;
    set.sigma = rinscal::ImuErrors{};
    for (int i = 0, n = args[4].toInt(); i < n; ++i) {
      NewSession s;
      s.unitSerial = i % 2 ? QStringLiteral("RINS-B") : QStringLiteral("RINS-A");
      s.operatorName = args[3];
      s.notes = QStringLiteral("%1 of %2").arg(i).arg(args[3]);
      const std::optional<qint64> id = a.createSession(s);
      set.value.gyro_bias.x() = i * 1e-9;
      if (!id || !a.addParameterSet(*id, ParameterKind::Estimate, set, true) ||
          !a.storeAcceptance(*id, QStringLiteral("{}"), true, QStringLiteral("{}")) ||
          !a.finishSession(*id, SessionState::Complete))
        return failed(a.lastError());
    }
    return 0;
  }
  if (args.size() == 4 && args[1] == QLatin1String("push")) {
    Archive from, to;
    if (const QString e = from.open(args[2]); !e.isEmpty()) return failed(e);
    if (const QString e = to.open(args[3]); !e.isEmpty()) return failed(e);
    const PushReport r = pushSessions(from, to, [](const PushedSession& p) {
      std::printf("copied %lld\n", static_cast<long long>(p.fromId));
      std::fflush(stdout);
    });
    return r.error.isEmpty() ? 0 : failed(r.error);
  }
  const bool step = args.size() == 5 && args[1] == QLatin1String("step");
  if (step || (args.size() == 5 && args[1] == QLatin1String("history"))) {
    Archive a;
    if (const QString e = a.open(args[2]); !e.isEmpty()) return failed(e);
    std::mt19937_64 rng(17);
    std::normal_distribution<double> gauss;
    rinscal::CalibVector sigma;
    for (int p = 0; p < rinscal::kNumCalibParams; ++p)
      sigma[p] = 1.5 * rinscal::calib_param_units()[p].si_per_unit;
    const auto& names = rinscal::calib_param_names();
    const auto index = [&](const char* name) {
      return static_cast<int>(
          std::find_if(names.begin(), names.end(), [&](const char* n) { return std::string(n) == name; }) -
          names.begin());
    };
    const int offParameter = index("accel.bias.y"), steppedParameter = index("accel.bias.x");
    for (int i = 0, n = args[4].toInt(); i < n; ++i) {
      NewSession s;
      s.unitSerial = args[3];
      s.startedUtc = QDateTime(QDate(2026, 1, 1).addDays(14 * i), QTime(9, 0), Qt::UTC);
      rinscal::CalibVector x;
      for (int p = 0; p < rinscal::kNumCalibParams; ++p) x[p] = 10.0 * sigma[p] + sigma[p] * gauss(rng);
      if (!step && i == 9) x[offParameter] += 40.0 * sigma[offParameter];
      if (step && i >= 8) x[steppedParameter] += 5.0 * sigma[steppedParameter];
      const rinscal::ParameterSet set{rinscal::ImuErrors::from_vector(x),
                                      rinscal::ImuErrors::from_vector(sigma)};
      const bool passed = step || (i != 5 && i != 17);
      const std::optional<qint64> id = a.createSession(s);
      if (!id || !a.addParameterSet(*id, ParameterKind::Estimate, set, passed) ||
          !a.storeAcceptance(*id, QStringLiteral("{}"), passed, QStringLiteral("{}")) ||
          !a.finishSession(*id, SessionState::Complete))
        return failed(a.lastError());
    }
    return 0;
  }
  return failed(QStringLiteral(
      "usage: rinscal_archive_writer sessions ARCHIVE STATION N | push FROM TO | history ARCHIVE UNIT N"
      " | step ARCHIVE UNIT N"));
}
