// Child process of the server archive tests (test_archive_server.cpp): a
// station writing into an archive while others do.
//   rinscal_archive_writer sessions ARCHIVE STATION N
//     N finished sessions, alternately of units RINS-A and RINS-B, each with
//     an estimate made active and an acceptance result;
//   rinscal_archive_writer push FROM TO
//     pushSessions(FROM, TO), a line "copied ID" after each commit.
// Exits 0, or 1 with the archive's message on stderr.

#include <QCoreApplication>
#include <cstdio>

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
  return failed(QStringLiteral("usage: rinscal_archive_writer sessions ARCHIVE STATION N | push FROM TO"));
}
