// rinscal --batch --list-sessions [--db FILE] [--unit SERIAL]: the archived sessions.

#include <cstdio>
#include <string>

#include "batch.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/db/archive.h"

namespace rinscal::app {

int runListSessions(const Options& options) {
  const QString dbPath = options.isSet("db") ? options.value("db") : db::Archive::defaultPath();
  db::Archive archive;
  open_archive(archive, options, dbPath);
  db::SessionFilter filter;
  filter.unitSerial = options.value("unit");
  const QList<db::SessionRecord> list = archive.listSessions(filter);
  std::printf("%zu session(s) in %s\n", static_cast<std::size_t>(list.size()), qPrintable(dbPath));
  std::printf("%6s  %-16s %-20s %-16s %-12s %-10s %-9s %9s %9s %8s  %s\n", "id", "unit", "started (UTC)",
              "operator", "station", "source", "state", "mean degC", "span degC", "degC/h", "log");
  for (const db::SessionRecord& r : list) {
    // "-" for a session whose log had no temperature.
    const auto cell = [&r](const char* format, double value) {
      char text[32] = "-";
      if (r.temperature.known()) std::snprintf(text, sizeof text, format, value);
      return std::string(text);
    };
    std::printf(
        "%6lld  %-16s %-20s %-16s %-12s %-10s %-9s %9s %9s %8s  %s\n", static_cast<long long>(r.id),
        qPrintable(r.unitSerial), qPrintable(r.startedUtc.toString(Qt::ISODate)), qPrintable(r.operatorName),
        qPrintable(r.station), qPrintable(db::toString(r.source)), qPrintable(db::toString(r.state)),
        cell("%.2f", r.temperature.mean_c).c_str(), cell("%.2f", r.temperature.span_c()).c_str(),
        cell("%+.2f", r.temperature.rate_c_per_h).c_str(),
        qPrintable(r.endReason.isEmpty() ? r.logPath : r.logPath + QStringLiteral(" (") + r.endReason + ')'));
  }
  return kAccepted;
}

}  // namespace rinscal::app
