// rinscal --batch --unit-history SERIAL [--db ARCHIVE] [--csv OUT.csv]
// [--json OUT.json] [--report OUT.pdf]: every parameter of a unit over its
// sessions, its repeatability and its control chart's violations.

#include <QDateTime>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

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

// A chart's figures in the parameter's user unit; null where it has no limits.
nlohmann::ordered_json limitOrNull(const ControlChart& c, double value, double k) {
  return c.has_limits() ? nlohmann::ordered_json(value / k) : nlohmann::ordered_json(nullptr);
}

// rinscal-unit-history/1 (docs/formats.md).
void writeJson(const db::ArchivedUnitHistory& h, const QString& serial, const std::string& filename) {
  using nlohmann::ordered_json;
  const UnitHistory& u = h.history;
  ordered_json sessions = ordered_json::array();
  for (int i = 0; i < h.sessions.size(); ++i)
    sessions.push_back({{"id", h.sessions[i].id},
                        {"date", str(utc(u.sessions[i].time_s))},
                        {"station", str(h.sessions[i].station)},
                        {"verdict", u.sessions[i].accepted ? "accepted" : "rejected"}});
  ordered_json charted = ordered_json::array();
  for (int i : u.charted) charted.push_back(h.sessions[i].id);
  ordered_json parameters = ordered_json::object();
  for (int p = 0; p < kNumCalibParams; ++p) {
    const ControlChart& c = u.charts[p];
    const double k = calib_param_units()[p].si_per_unit;
    const auto scaled = [k](const std::vector<double>& v) {
      ordered_json a = ordered_json::array();
      for (double x : v) a.push_back(x / k);
      return a;
    };
    ordered_json violations = ordered_json::array();
    for (const ControlViolation& v : c.violations)
      violations.push_back(
          {{"session", h.sessions[u.charted[v.point]].id}, {"rule", control_rule_id(v.rule)}});
    parameters[calib_param_names()[p]] = {{"unit", calib_param_units()[p].unit},
                                          {"values", scaled(c.values)},
                                          {"center", limitOrNull(c, c.center, k)},
                                          {"sigma", limitOrNull(c, c.sigma, k)},
                                          {"sigma_moving_range", limitOrNull(c, c.moving_range_sigma, k)},
                                          {"sigma_stated", limitOrNull(c, c.stated_sigma, k)},
                                          {"ucl", limitOrNull(c, c.ucl, k)},
                                          {"lcl", limitOrNull(c, c.lcl, k)},
                                          {"ewma", scaled(c.ewma)},
                                          {"ewma_ucl", scaled(c.ewma_ucl)},
                                          {"ewma_lcl", scaled(c.ewma_lcl)},
                                          {"violations", violations}};
  }
  const ordered_json j = {{"format", "rinscal-unit-history/1"},
                          {"unit", str(serial)},
                          {"sessions", sessions},
                          {"chart",
                           {{"sessions", charted},
                            {"baseline_sessions", kControlBaseline},
                            {"ewma_lambda", kEwmaLambda},
                            {"ewma_l", kEwmaL}}},
                          {"parameters", parameters}};
  write_text(j.dump(2) + "\n", filename);
}

// The rules a chart's point broke, joined: "1 beyond 3 sigma; EWMA beyond its limit".
std::string rulesAt(const ControlChart& c, int point) {
  std::string out;
  for (const ControlViolation& v : c.violations)
    if (v.point == point) out += (out.empty() ? "" : "; ") + std::string(control_rule_text(v.rule));
  return out;
}

// Each parameter's limits, the sessions flagged and the first of them; then
// each flagged session with the rules it broke, by session: what a session
// broke reads in one place. Indented under the repeatability table.
void printCharts(const db::ArchivedUnitHistory& h) {
  const UnitHistory& u = h.history;
  std::printf(
      "\ncontrol charts over the %zu accepted session(s) with a sigma: limits from the first %d (centre their"
      " mean,\nsigma the larger of their mean moving range / %g and the RMS of their 1-sigma, limits 3 "
      "sigma),"
      " EWMA\nlambda %g, L %g\n",
      u.charted.size(), kControlBaseline, kMovingRangeD2, kEwmaLambda, kEwmaL);
  if (static_cast<int>(u.charted.size()) < kControlBaseline) {
    std::printf("  no limits yet: %d more accepted session(s) needed\n",
                kControlBaseline - static_cast<int>(u.charted.size()));
    return;
  }
  std::printf("  %-24s %-7s %13s %13s %13s %8s  %s\n", "parameter", "unit", "lcl", "centre", "ucl", "flagged",
              "first (session)");
  std::vector<std::pair<int, int>> flagged;  // (point, parameter), each once
  for (int p = 0; p < kNumCalibParams; ++p) {
    const ControlChart& c = u.charts[p];
    const double k = calib_param_units()[p].si_per_unit;
    std::vector<int> points;
    for (const ControlViolation& v : c.violations)
      if (points.empty() || points.back() != v.point) points.push_back(v.point);
    for (int point : points) flagged.push_back({point, p});
    if (c.has_limits())
      std::printf("  %-24s %-7s %13.6g %13.6g %13.6g %8zu  %s\n", calib_param_names()[p],
                  calib_param_units()[p].unit, c.lcl / k, c.center / k, c.ucl / k, points.size(),
                  points.empty() ? "-" : u.sessions[u.charted[points.front()]].label.c_str());
    else
      std::printf("  %-24s %-7s %41s %8s  -\n", calib_param_names()[p], calib_param_units()[p].unit,
                  "no limits: no scatter and no sigma", "-");
  }
  if (flagged.empty()) {
    std::printf("no violation\n");
    return;
  }
  std::stable_sort(flagged.begin(), flagged.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::printf("violations (session, parameter, rules):\n");
  for (const auto& [point, p] : flagged)
    std::printf("  %8s  %-24s %s\n", u.sessions[u.charted[point]].label.c_str(), calib_param_names()[p],
                rulesAt(u.charts[p], point).c_str());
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
    printCharts(*h);
  }
  if (o.isSet("csv")) writeCsv(*h, o.text("csv"));
  if (o.isSet("json")) writeJson(*h, serial, o.text("json"));
  if (o.isSet("report")) {
    const report::UnitHistoryReportData rd{serial, archive.path(), db::softwareVersion(),
                                           QDateTime::currentDateTimeUtc(), &*h};
    write_pdf(o, !o.isSet("quiet"),
              [&](const QString& filename) { return report::writeUnitHistoryPdf(rd, filename); });
  }
  return kAccepted;
}

}  // namespace rinscal::app
