// rinscal --batch --verify (--log FILE | --simulate [--scenario FILE])
//   (--params P.json | --thermal T.json | --db ARCHIVE --session N) [--json OUT.json] [--csv OUT.csv]
//   [--report OUT.pdf]:
// free inertial navigation of the log with the parameter set (or a thermal
// model's, at each sample's temperature) and with the
// nominal model (no compensation), both in one pass over the streamed log;
// the figures, the drift limit's verdict (rinscal-limits/1), rinscal-verify/1,
// the error series, the report page, and the archive entry with the session
// whose parameters were used.

#include <QDateTime>
#include <QFileInfo>
#include <cstdio>
#include <fstream>
#include <optional>

#include "batch.h"
#include "input/job_input.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/calibration/acceptance.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/provenance.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/io/document/settings_file.h"
#include "rinscal/io/document/thermal_file.h"
#include "rinscal/math/units.h"
#include "rinscal/report/verification_report.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/verification/verifier.h"

namespace rinscal::app {
namespace {

void write_series_csv(const VerificationResult& with, const VerificationResult& without,
                      const std::string& filename) {
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  out << "# rinscal-verify-csv 1\n# errors of the rotation centre (ENU) and of the base attitude;"
         " comp_: with the parameters, nominal_: uncompensated\nt_s";
  for (const char* p : {"comp_", "nominal_"})
    for (const char* c :
         {"east_m", "north_m", "up_m", "radial_m", "v_east_m_s", "v_north_m_s", "v_up_m_s",
          "tilt_east_arcsec", "tilt_north_arcsec", "heading_arcsec", "predicted_radial_rms_m"})
      out << ',' << p << c;
  out << '\n';
  const std::size_t n = std::min(with.series.size(), without.series.size());
  char buf[64];
  const auto put = [&](double x) {
    std::snprintf(buf, sizeof buf, ",%.6g", x);
    out << buf;
  };
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%.3f", with.series[i].t_s);
    out << buf;
    for (const VerificationPoint* p : {&with.series[i], &without.series[i]}) {
      for (int k = 0; k < 3; ++k) put(p->position_error_m[k]);
      put(p->radial_error_m);
      for (int k = 0; k < 3; ++k) put(p->velocity_error_m_s[k]);
      for (int k = 0; k < 3; ++k) put(units::to_arcsec(p->attitude_error_rad[k]));
      put(p->predicted_radial_rms_m);
    }
    out << '\n';
  }
  out.flush();
  if (!out) throw Failure{kBadInput, filename + ": cannot write"};
}

void print_figures(const char* what, const VerificationResult& r) {
  const VerificationSummary& s = r.summary;
  std::printf("%-14s %12.4f %14.1f %12.1f %14.1f %16.4f\n", what, units::to_nmi_per_h(s.drift_m_s),
              s.max_position_error_m, s.final_position_error_m, units::to_arcsec(s.final_heading_error_rad),
              units::to_nmi_per_h(s.predicted_drift_m_s));
}

// The parameters to navigate with (--params, --db --session, else a
// simulation's truth), how the outputs name them, and the archive session
// they come from, which the verification is archived with.
struct Parameters {
  ImuErrors value;
  std::string name;
  std::optional<qint64> sessionId;
  std::optional<ThermalModel> thermal;  // --thermal: value is its at_reference
  std::optional<ImuErrors> sigma;       // of value, when the set has one: the consistency is judged
};

Parameters parametersToVerify(const Options& o, db::Archive& archive, const JobInput& input) {
  if (o.isSet("params")) {
    const ParameterSet p = load_params(o.text("params"));
    return {p.value, o.text("params"), std::nullopt, {}, p.sigma};
  }
  if (o.isSet("thermal")) {
    const ThermalModel model = load_thermal(o.text("thermal")).model;
    return {model.at_reference, o.text("thermal") + " at the log's temperature", std::nullopt, model, {}};
  }
  if (o.isSet("session")) {
    open_archive(archive, o, o.value("db"));
    const auto sessionId = static_cast<qint64>(o.number("session", 1.0));
    std::optional<db::ParameterSetRecord> estimate;
    for (const db::ParameterSetRecord& p : archive.parameterSets(sessionId))
      if (p.kind == db::ParameterKind::Estimate) estimate = p;
    if (!estimate)
      throw Failure{kBadInput,
                    o.text("db") + ": session " + o.text("session") + " has no parameter estimate"};
    const ParameterSet p = estimate->parameters();
    return {p.value, "session " + o.text("session") + " of " + o.text("db"), sessionId, {}, p.sigma};
  }
  if (input.simulated()) return {input.scenario()->truth, "the simulated truth", std::nullopt, {}, {}};
  throw Failure{kBadInput, "--verify needs --params P.json, --thermal T.json or --db ARCHIVE --session N"};
}

void printVerification(const Verification& v, const JobInput& input, const Parameters& params,
                       const DriftVerdict& verdict) {
  const VerificationResult& compensated = v.compensated;
  std::printf(
      "verification of %s on %s: %zu samples at %.0f Hz (%.0f s); aligned on %.0f s (heading 1-sigma %.1f "
      "arcsec), then %.0f s of free navigation; attitude against %s\n",
      params.name.c_str(), input.name().c_str(), v.samples, input.header().rate_hz, v.duration_s,
      compensated.alignment_s, units::to_arcsec(compensated.alignment_heading_sigma_rad),
      compensated.summary.navigation_s,
      compensated.attitude_from_log ? "the base attitude the log declares" : "the aligned attitude");
  std::printf("%-14s %12s %14s %12s %14s %16s\n", "", "drift nmi/h", "max error m", "final m",
              "heading arcsec", "noise-limited");
  print_figures("compensated", compensated);
  print_figures("uncompensated", v.uncompensated);
  std::printf(
      "drift: least-squares slope of the radial error through the origin; noise-limited: the same slope of "
      "the RMS radial error the alignment and the sensor white noise predict\n");
  print_noise(compensated.noise);
  if (const auto& c = compensated.summary.with_calibration)
    std::printf(
        "with the calibration's uncertainty (the parameters' sigma, propagated with the alignment and the "
        "noise): RMS radial error %.1f m largest, %.1f m final, drift %.4f nmi/h\n",
        c->max_radial_rms_m, c->final_radial_rms_m, units::to_nmi_per_h(c->drift_m_s));
  const ConsistencyVerdict& consistency = v.consistency;
  std::printf("consistency with the calibration: %s: %s\n", consistency.reason.c_str(),
              consistency.state == VerificationConsistency::Consistent      ? "CONSISTENT"
              : consistency.state == VerificationConsistency::NotConsistent ? "NOT CONSISTENT"
                                                                            : "CANNOT JUDGE");
  if (params.thermal) {
    const SessionTemperature& t = v.temperature;
    std::printf(
        "thermal model: the parameters at each sample's temperature; the log %.2f degC (%.2f to %.2f), the "
        "model fitted over %.2f to %.2f degC\n",
        t.mean_c, t.min_c, t.max_c, params.thermal->min_c, params.thermal->max_c);
  }
  std::printf("drift limit: %s: %s\n", verdict.reason.c_str(), verdict.passed ? "ACCEPTED" : "REJECTED");
}

void writeVerificationReport(const Options& o, const JobInput& input, const Verification& v,
                             const Parameters& params, const AcceptanceLimits& limits,
                             const DriftVerdict& verdict) {
  report::VerificationReportData rd;
  rd.unitSerial = input.unitSerial();
  rd.operatorName = operator_name(o);
  rd.softwareVersion = QStringLiteral("rinscal ") + db::softwareVersion();
  rd.createdUtc = QDateTime::currentDateTimeUtc();
  rd.site = input.header().site;
  rd.logName = o.isSet("log") ? QFileInfo(o.value("log")).fileName() : QStringLiteral("simulated session");
  rd.parametersName = QString::fromStdString(params.name);
  rd.durationS = v.duration_s;
  rd.rateHz = input.header().rate_hz;
  rd.compensated = &v.compensated;
  rd.uncompensated = &v.uncompensated;
  rd.verdict = verdict;
  rd.consistency = v.consistency;
  rd.limitsName = QString::fromStdString(!limits.name.empty() ? limits.name
                                         : o.isSet("limits")  ? o.text("limits")
                                                              : std::string("the default limits"));
  write_pdf(o, !o.isSet("quiet"),
            [&](const QString& filename) { return report::writeVerificationPdf(rd, filename); });
}

}  // namespace

int runVerify(const Options& o) {
  if (o.isSet("simulate") == o.isSet("log"))
    throw Failure{kBadInput, "--verify: give exactly one input: --log FILE or --simulate"};
  if (o.isSet("params") + o.isSet("thermal") + o.isSet("session") > 1)
    throw Failure{kBadInput,
                  "--verify: give one of --params FILE, --thermal FILE or --db ARCHIVE --session N"};
  if (o.isSet("session") && !o.isSet("db")) throw Failure{kBadInput, "--session N goes with --db ARCHIVE"};
  if (o.isSet("db") && !o.isSet("session"))
    throw Failure{kBadInput,
                  "--verify --db ARCHIVE: give --session N, the session whose parameters to verify"};
  const bool verbose = !o.isSet("quiet");
  // The noise of the prediction as a calibration takes it (--settings, --noise,
  // a simulated unit's declaration, else the initial dwell's, else the defaults).
  CalibrationSettings noise = calibration_settings(o);
  JobInput input(o, {verification_scenario, std::nullopt, true}, noise);
  VerificationSettings vs;
  vs.filter.gyro_arw_rad_sqrt_s = noise.filter.gyro_arw_rad_sqrt_s;
  vs.filter.accel_vrw_m_s_sqrt_s = noise.filter.accel_vrw_m_s_sqrt_s;
  vs.noise_origin = noise.noise_origin;
  vs.identify_noise = noise.identify_noise;
  db::Archive archive;
  const Parameters params = parametersToVerify(o, archive, input);
  const AcceptanceLimits limits = o.isSet("limits") ? load_limits(o.text("limits")) : default_limits();
  check_report_folder(o);

  if (params.thermal && !input.header().has_temperature)
    throw Failure{kBadInput, input.name() + ": no IMU temperature in the log: --thermal needs one"};
  Verifier verifier =
      params.thermal
          ? Verifier(input.header(), *params.thermal, vs)
          : Verifier(input.header(), params.value, vs,
                     params.sigma ? std::optional(diagonal_covariance(*params.sigma)) : std::nullopt);
  input.stream([&](const ImuSample& raw) { verifier.push(raw); });
  const Verification v = verifier.finish();
  if (params.thermal && !v.temperature.known())
    throw Failure{kBadInput,
                  input.name() + ": no sample has a plausible IMU temperature: --thermal needs one"};
  // Beyond the fitted sessions the model extrapolates: said, not refused.
  if (params.thermal &&
      (v.temperature.min_c < params.thermal->min_c || v.temperature.max_c > params.thermal->max_c))
    std::fprintf(
        stderr,
        "rinscal: warning: the log's temperature (%.2f to %.2f degC) leaves the thermal model's range"
        " (%.2f to %.2f degC): the model extrapolates\n",
        v.temperature.min_c, v.temperature.max_c, params.thermal->min_c, params.thermal->max_c);
  for (const VerificationResult* r : {&v.compensated, &v.uncompensated})
    if (!r->ok) throw Failure{kBadInput, input.name() + ": cannot verify: " + r->error};
  const DriftVerdict verdict = evaluate_drift(limits, v.compensated.summary.drift_m_s);

  if (verbose) printVerification(v, input, params, verdict);
  const std::string resultJson = verification_to_json(v, params.name, verdict);
  if (o.isSet("json")) write_text(resultJson, o.text("json"));
  if (o.isSet("csv")) write_series_csv(v.compensated, v.uncompensated, o.text("csv"));
  if (params.sessionId) {
    if (!archive.storeVerification(*params.sessionId, input.archivedLogPath(), verdict.passed,
                                   QString::fromStdString(resultJson)))
      throw Failure{kInternalError, "archive: " + str(archive.lastError())};
    if (verbose)
      std::printf("archived with session %lld in %s\n", static_cast<long long>(*params.sessionId),
                  qPrintable(archive.path()));
  }
  if (o.isSet("report")) writeVerificationReport(o, input, v, params, limits, verdict);
  return verdict.passed ? kAccepted : kRejected;
}

}  // namespace rinscal::app
