// rinscal --batch --fleet [--db ARCHIVE] [--model M] [--json OUT.json]: each
// parameter over the archive's units, each by its latest accepted session,
// and the units that stand out.

#include <QDateTime>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "batch.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/db/fleet.h"
#include "rinscal/db/provenance.h"

namespace rinscal::app {
namespace {

std::string modelText(const QString& model) { return model.isEmpty() ? "(none)" : str(model); }

// "FL-5 (+12.3)": a unit and its z, the largest first.
std::string outliersText(const db::ArchivedFleet& f, const FleetParameter& r) {
  std::string out;
  char z[32];
  for (int i : r.outliers) {
    std::snprintf(z, sizeof z, "%+.1f", r.z[static_cast<std::size_t>(i)]);
    out += (out.empty() ? "" : ", ") + str(f.units[i].serial) + " (" + z + ")";
  }
  return out;
}

void print(const db::ArchivedFleet& f, const QString& archive, const std::optional<QString>& model) {
  std::printf("fleet in %s%s: %d unit(s), each by its latest accepted session\n", qPrintable(archive),
              model ? (" of model " + modelText(*model)).c_str() : "", static_cast<int>(f.units.size()));
  std::printf("%-16s  %-16s  %8s  %s\n", "unit", "model", "session", "started (UTC)");
  for (int i = 0; i < f.units.size(); ++i)
    std::printf("%-16s  %-16s  %8lld  %s\n", qPrintable(f.units[i].serial),
                modelText(f.units[i].model).c_str(), static_cast<long long>(f.sessions[i].id),
                qPrintable(f.sessions[i].startedUtc.toString(Qt::ISODate)));
  if (!f.uncounted.isEmpty()) {
    std::string names;
    for (const db::UnitRecord& u : f.uncounted) names += (names.empty() ? "" : ", ") + str(u.serial);
    std::printf("not counted, no accepted session with a sigma: %s\n", names.c_str());
  }
  std::printf(
      "\na unit stands out where it lies more than %g robust sd from the median (the modified z-score of\n"
      "Iglewicz and Hoaglin; robust sd 1.4826 x MAD, never below the typical unit sigma; %d units at "
      "least)\n",
      kFleetZ, kFleetMinUnits);
  std::printf("%-24s %-7s %13s %13s %13s  %s\n", "parameter", "unit", "median", "robust sd", "typical sigma",
              "stand out (z)");
  for (int p = 0; p < kNumCalibParams; ++p) {
    const FleetParameter& r = f.fleet.parameters[p];
    const double k = calib_param_units()[p].si_per_unit;
    const std::string out = outliersText(f, r);
    std::printf("%-24s %-7s %13.6g %13.6g %13.6g%s%s\n", calib_param_names()[p], calib_param_units()[p].unit,
                r.median / k, r.spread / k, r.typical_sigma / k, out.empty() ? "" : "  ", out.c_str());
  }
  const std::vector<int> out = f.fleet.outlier_units();
  if (out.empty()) {
    std::printf("\nno unit stands out\n");
    return;
  }
  std::printf("\n%zu unit(s) stand out:\n", out.size());
  for (int i : out) {
    std::string params;
    for (int p = 0; p < kNumCalibParams; ++p) {
      const std::vector<int>& o = f.fleet.parameters[p].outliers;
      if (std::find(o.begin(), o.end(), i) != o.end())
        params += (params.empty() ? "" : ", ") + std::string(calib_param_names()[p]);
    }
    std::printf("  %s: %s\n", qPrintable(f.units[i].serial), params.c_str());
  }
}

// rinscal-fleet/1 (docs/formats.md), user units.
nlohmann::ordered_json toJson(const db::ArchivedFleet& f, const QString& archive,
                              const std::optional<QString>& model) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["format"] = "rinscal-fleet/1";
  j["archive"] = str(archive);
  j["model"] = model ? ordered_json(str(*model)) : ordered_json(nullptr);
  j["software"] = str(db::softwareVersion());
  j["created_utc"] = str(QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
  j["z_limit"] = kFleetZ;
  j["min_units"] = kFleetMinUnits;
  ordered_json units = ordered_json::array();
  for (int i = 0; i < f.units.size(); ++i)
    units.push_back({{"serial", str(f.units[i].serial)},
                     {"model", str(f.units[i].model)},
                     {"session", f.sessions[i].id},
                     {"session_uid", str(f.sessions[i].uid)},
                     {"started_utc", str(f.sessions[i].startedUtc.toString(Qt::ISODate))}});
  j["units"] = units;
  ordered_json uncounted = ordered_json::array();
  for (const db::UnitRecord& u : f.uncounted) uncounted.push_back(str(u.serial));
  j["uncounted"] = uncounted;
  ordered_json parameters = ordered_json::object();
  for (int p = 0; p < kNumCalibParams; ++p) {
    const FleetParameter& r = f.fleet.parameters[p];
    const double k = calib_param_units()[p].si_per_unit;
    ordered_json values = ordered_json::array(), sigmas = ordered_json::array(), z = ordered_json::array(),
                 outliers = ordered_json::array();
    for (std::size_t i = 0; i < f.fleet.units.size(); ++i) {
      values.push_back(f.fleet.units[i].estimate.value.to_vector()[p] / k);
      sigmas.push_back(f.fleet.units[i].estimate.sigma->to_vector()[p] / k);
      z.push_back(r.z[i]);
    }
    for (int i : r.outliers)
      outliers.push_back({{"unit", str(f.units[i].serial)}, {"z", r.z[static_cast<std::size_t>(i)]}});
    parameters[calib_param_names()[p]] = {{"unit", calib_param_units()[p].unit},
                                          {"median", r.median / k},
                                          {"robust_sd", r.spread / k},
                                          {"typical_sigma", r.typical_sigma / k},
                                          {"scale", r.scale / k},
                                          {"values", values},
                                          {"sigma", sigmas},
                                          {"z", z},
                                          {"outliers", outliers}};
  }
  j["parameters"] = parameters;
  ordered_json standOut = ordered_json::array();
  for (int i : f.fleet.outlier_units()) standOut.push_back(str(f.units[i].serial));
  j["outlier_units"] = standOut;
  return j;
}

}  // namespace

int runFleet(const Options& o) {
  db::Archive archive;
  open_archive(archive, o, o.isSet("db") ? o.value("db") : db::Archive::defaultPath());
  const std::optional<QString> model = o.isSet("model") ? std::optional(o.value("model")) : std::nullopt;
  QString why;
  const std::optional<db::ArchivedFleet> f = db::loadFleet(archive, model, &why);
  if (!f) throw Failure{kBadInput, str(archive.path() + QStringLiteral(": ") + why)};
  if (f->units.isEmpty())
    throw Failure{kBadInput, str(archive.path()) + ": no unit" +
                                 (model ? " of model " + modelText(*model) : std::string()) +
                                 " has an accepted session with a sigma"};
  if (!o.isSet("quiet")) print(*f, archive.path(), model);
  if (o.isSet("json")) {
    write_text(toJson(*f, archive.path(), model).dump(2) + "\n", o.text("json"));
    if (!o.isSet("quiet")) std::printf("wrote %s\n", o.text("json").c_str());
  }
  return kAccepted;
}

}  // namespace rinscal::app
