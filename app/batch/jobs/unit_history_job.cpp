// rinscal --batch --unit-history SERIAL [--db ARCHIVE] [--csv OUT.csv]
// [--report OUT.pdf]: every parameter of a unit over its sessions and its
// repeatability.

#include <QDateTime>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "batch.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/db/provenance.h"
#include "rinscal/db/unit_history.h"
#include "rinscal/report/unit_history_report.h"

namespace rinscal::app {
namespace {

QString utc(double time_s) {
  return QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(time_s * 1000.0), Qt::UTC).toString(Qt::ISODate);
}

bool isOutlier(const Repeatability& r, int session) {
  return std::find(r.outliers.begin(), r.outliers.end(), session) != r.outliers.end();
}

// One row per session and parameter, user units.
void writeCsv(const db::ArchivedUnitHistory& h, const std::string& filename) {
  std::ofstream out(filename, std::ios::trunc);
  if (!out) throw Failure{kBadInput, filename + ": cannot write"};
  out << "session,uid,station,started_utc,accepted,parameter,unit,value,sigma,outlier\n";
  char value[64], sigma[64];
  for (int i = 0; i < h.sessions.size(); ++i) {
    const UnitSession& u = h.history.sessions[i];
    const CalibVector x = u.estimate.value.to_vector();
    const CalibVector s = u.estimate.sigma ? u.estimate.sigma->to_vector() : CalibVector::Constant(NAN);
    for (int p = 0; p < kNumCalibParams; ++p) {
      const double k = calib_param_units()[p].si_per_unit;
      std::snprintf(value, sizeof value, "%.9g", x[p] / k);
      std::snprintf(sigma, sizeof sigma, "%.9g", s[p] / k);
      out << u.label << ',' << str(h.sessions[i].uid) << ',' << str(h.sessions[i].station) << ','
          << str(utc(u.time_s)) << ',' << (u.accepted ? "yes" : "no") << ',' << calib_param_names()[p] << ','
          << calib_param_units()[p].unit << ',' << value << ',' << (u.estimate.sigma ? sigma : "") << ','
          << (isOutlier(h.history.parameters[p], i) ? "yes" : "no") << '\n';
    }
  }
  if (!out.flush()) throw Failure{kBadInput, filename + ": cannot write"};
}

}  // namespace

int runUnitHistory(const Options& o) {
  const QString serial = o.value("unit-history");
  db::Archive archive;
  open_archive(archive, o, o.isSet("db") ? o.value("db") : db::Archive::defaultPath());
  QString why;
  const std::optional<db::ArchivedUnitHistory> h = db::loadUnitHistory(archive, serial, &why);
  if (!h) throw Failure{kBadInput, str(archive.path() + QStringLiteral(": ") + why)};
  if (h->sessions.isEmpty())
    throw Failure{kBadInput, str(archive.path()) + ": unit " + str(serial) +
                                 " has no finished session with an estimate"};
  const std::vector<UnitSession>& sessions = h->history.sessions;
  int accepted = 0;
  for (const UnitSession& u : sessions) accepted += u.accepted;
  if (!o.isSet("quiet")) {
    std::printf("unit %s in %s: %zu session(s), %d accepted, %s to %s\n", qPrintable(serial),
                qPrintable(archive.path()), sessions.size(), accepted,
                qPrintable(utc(sessions.front().time_s)), qPrintable(utc(sessions.back().time_s)));
    std::printf("%8s  %-20s  %-16s  %-8s  %s\n", "session", "started (UTC)", "station", "accepted",
                "temperature");
    for (int i = 0; i < h->sessions.size(); ++i)
      std::printf("%8s  %-20s  %-16s  %-8s  %s\n", sessions[i].label.c_str(),
                  qPrintable(utc(sessions[i].time_s)), qPrintable(h->sessions[i].station),
                  sessions[i].accepted ? "yes" : "no", temperature_text(h->sessions[i].temperature).c_str());
    std::printf(
        "\nrepeatability over the accepted sessions (outliers left out; an outlier lies more than %g robust\n"
        "standard deviations from the median): sd/sigma near 1 means the sigmas are honest and the unit"
        " stable\n",
        kOutlierZ);
    std::printf("%-24s %-7s %3s %13s %13s %13s %9s  %s\n", "parameter", "unit", "n", "mean", "sd",
                "mean sigma", "sd/sigma", "outliers (session)");
    for (int p = 0; p < kNumCalibParams; ++p) {
      const Repeatability& r = h->history.parameters[p];
      const double k = calib_param_units()[p].si_per_unit;
      std::string outliers;
      for (int i : r.outliers) outliers += (outliers.empty() ? "" : " ") + sessions[i].label;
      std::printf("%-24s %-7s %3d %13.6g %13.6g %13.6g %9.2f  %s\n", calib_param_names()[p],
                  calib_param_units()[p].unit, r.sessions, r.mean / k, r.sd / k, r.mean_sigma / k, r.ratio,
                  outliers.c_str());
    }
  }
  if (o.isSet("csv")) writeCsv(*h, o.text("csv"));
  if (o.isSet("report")) {
    const report::UnitHistoryReportData rd{serial, archive.path(), db::softwareVersion(),
                                           QDateTime::currentDateTimeUtc(), &*h};
    write_pdf(o, !o.isSet("quiet"),
              [&](const QString& filename) { return report::writeUnitHistoryPdf(rd, filename); });
  }
  return kAccepted;
}

}  // namespace rinscal::app
