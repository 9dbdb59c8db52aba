// rinscal --batch --thermal-fit --db ARCHIVE --unit SERIAL [--order auto|1|2]
// [--reference-c 20] [--save-thermal OUT.json] [--report OUT.pdf]: the unit's
// thermal model over its accepted sessions
// (core/include/rinscal/calibration/thermal_fit.h), and its thermal report.

#include <QDateTime>
#include <cmath>
#include <cstdio>

#include "batch.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/db/provenance.h"
#include "rinscal/db/thermal_campaign.h"
#include "rinscal/io/document/thermal_file.h"
#include "rinscal/report/thermal_report.h"

namespace rinscal::app {
namespace {

ThermalOrder order_option(const Options& o) {
  if (!o.isSet("order") || o.text("order") == "auto") return ThermalOrder::Auto;
  if (o.text("order") == "1") return ThermalOrder::Linear;
  if (o.text("order") == "2") return ThermalOrder::Quadratic;
  throw Failure{kBadInput, "--order: expected auto, 1 or 2, got \"" + o.text("order") + "\""};
}

// User unit of parameter p (0..30) and its SI size.
const char* unit_name(int p) { return p < kNumCalibParams ? calib_param_units()[p].unit : "us"; }
double unit_si(int p) { return p < kNumCalibParams ? calib_param_units()[p].si_per_unit : 1e-6; }

void print_fit(const ThermalFit& fit) {
  const ThermalModel& m = fit.model;
  std::printf("%8s  %16s  %13s  %s\n", "session", "temperature degC", "rate degC/h", "direction");
  for (const ThermalFitSession& s : fit.sessions)
    std::printf("%8s  %16.2f  %13.2f  %s\n", s.id.c_str(), s.temperature_c, s.rate_c_per_h,
                thermal_direction_name(s.direction));
  std::printf(
      "\np(T) = p(T_ref) + c1 (T - T_ref) + c2 (T - T_ref)^2, T_ref %g degC, sessions from %.2f to %.2f "
      "degC;\n"
      "order 2 where |z(c2)| > %g; sigmas scaled by the Birge ratio sqrt(chi2/dof) where it exceeds 1\n",
      m.coefficients.reference_c, m.min_c, m.max_c, kThermalQuadraticZ);
  std::printf("%-24s %-7s %5s %12s %10s %12s %10s %12s %10s %9s %7s\n", "parameter", "unit", "order",
              "p(T_ref)", "sigma", "c1 /degC", "sigma", "c2 /degC^2", "sigma", "chi2/dof", "z(c2)");
  const ThermalVector ref = thermal_vector(m.at_reference), c1 = thermal_vector(m.coefficients.per_c),
                      c2 = thermal_vector(m.coefficients.per_c2),
                      s_ref = thermal_vector(m.sigma_at_reference), s1 = thermal_vector(m.sigma_per_c),
                      s2 = thermal_vector(m.sigma_per_c2);
  for (int p = 0; p < kNumThermalParams; ++p) {
    const ThermalParameterFit& f = fit.parameters[p];
    if (m.order[p] == 0) {
      std::printf("%-24s %-7s %5d  not estimated by the sessions\n", thermal_param_names()[p], unit_name(p),
                  0);
      continue;
    }
    const double k = unit_si(p);
    // "-" for what the fit has not got: no dof, no quadratic term, no order test.
    char chi[32] = "-", quad[48] = "           -          -", z[16] = "-";
    if (f.dof > 0) std::snprintf(chi, sizeof chi, "%.2f", f.chi2 / f.dof);
    if (m.order[p] == 2) std::snprintf(quad, sizeof quad, "%12.5g %10.3g", c2[p] / k, s2[p] / k);
    if (!std::isnan(f.quadratic_z)) std::snprintf(z, sizeof z, "%.2f", f.quadratic_z);
    std::printf("%-24s %-7s %5d %12.5g %10.3g %12.5g %10.3g %s %9s %7s\n", thermal_param_names()[p],
                unit_name(p), m.order[p], ref[p] / k, s_ref[p] / k, c1[p] / k, s1[p] / k, quad, chi, z);
  }
  if (fit.outliers.empty()) {
    std::printf("\nno outliers: every session within %g of its own sigma\n", kThermalOutlierZ);
  } else {
    std::printf("\noutliers (residual beyond %g of the session's own sigma):\n", kThermalOutlierZ);
    for (const ThermalOutlier& o : fit.outliers)
      std::printf("  session %s  %-24s z %+.2f\n", fit.sessions[o.session].id.c_str(),
                  thermal_param_names()[o.parameter], o.z);
  }
  if (fit.hysteresis.empty()) {
    std::printf("hysteresis: no heating and cooling sessions within %g degC of each other\n",
                fit.hysteresis_tolerance_c);
    return;
  }
  std::printf("hysteresis (heating - cooling within %g degC, the model's change between them taken out):\n",
              fit.hysteresis_tolerance_c);
  for (const ThermalHysteresis& h : fit.hysteresis) {
    int worst = -1;
    for (int p = 0; p < kNumThermalParams; ++p)
      if (!std::isnan(h.z[p]) && (worst < 0 || std::abs(h.z[p]) > std::abs(h.z[worst]))) worst = p;
    const ThermalFitSession &a = fit.sessions[h.heating], &b = fit.sessions[h.cooling];
    std::printf("  sessions %s (%.2f degC) - %s (%.2f degC): largest %s %+.4g %s, z %+.2f\n", a.id.c_str(),
                a.temperature_c, b.id.c_str(), b.temperature_c, thermal_param_names()[worst],
                h.difference[worst] / unit_si(worst), unit_name(worst), h.z[worst]);
  }
}

}  // namespace

int runThermalFit(const Options& o) {
  if (!o.isSet("unit")) throw Failure{kBadInput, "--thermal-fit needs --unit SERIAL"};
  const QString serial = o.value("unit");
  ThermalFitOptions options;
  options.order = order_option(o);
  if (o.isSet("reference-c")) {
    options.reference_c = o.number("reference-c", kMinTemperatureC);
    if (options.reference_c > kMaxTemperatureC)
      throw Failure{kBadInput, "--reference-c: expected a temperature within -100..200 degC, got \"" +
                                   o.text("reference-c") + "\""};
  }
  db::Archive archive;
  open_archive(archive, o, o.isSet("db") ? o.value("db") : db::Archive::defaultPath());
  QString why;
  std::optional<db::ThermalCampaign> campaign = db::loadThermalCampaign(archive, serial, options, &why);
  if (!campaign) throw Failure{kBadInput, str(archive.path() + QStringLiteral(": ") + why)};
  const bool verbose = !o.isSet("quiet");
  // Not an error: a campaign may hold sessions from before the unit had a sensor.
  if (campaign->withoutTemperature > 0)
    std::fprintf(stderr, "rinscal: %d accepted session(s) left out: their log had no temperature\n",
                 campaign->withoutTemperature);
  if (campaign->withoutSigma > 0)
    std::fprintf(stderr, "rinscal: %d accepted session(s) left out: their estimate has no sigma\n",
                 campaign->withoutSigma);
  if (!campaign->fit)
    throw Failure{kBadInput, str(archive.path()) + ": unit " + str(serial) + ", " +
                                 std::to_string(campaign->inputs.size()) +
                                 " accepted session(s) with a temperature: " + str(campaign->whyNoFit)};
  const ThermalFit& fit = *campaign->fit;
  if (verbose) {
    std::printf("thermal fit of unit %s in %s: %zu accepted session(s) with a temperature\n",
                qPrintable(serial), qPrintable(archive.path()), campaign->inputs.size());
    print_fit(fit);
  }
  if (o.isSet("save-thermal")) {
    save_thermal(fit, o.text("save-thermal"));
    if (verbose) std::printf("wrote %s (rinscal-thermal/1)\n", o.text("save-thermal").c_str());
  }
  if (o.isSet("report")) {
    const report::ThermalReportData rd{serial, archive.path(),
                                       QStringLiteral("rinscal ") + db::softwareVersion(),
                                       QDateTime::currentDateTimeUtc(), &*campaign};
    write_pdf(o, verbose, [&](const QString& filename) { return report::writeThermalPdf(rd, filename); });
  }
  return kAccepted;
}

}  // namespace rinscal::app
