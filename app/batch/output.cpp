#include "output.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <QApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QSysInfo>

#include "batch.h"
#include "options.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/provenance.h"
#include "rinscal/io/document/settings_file.h"
#include "rinscal/math/units.h"
#include "rinscal/report/language.h"
#include "rinscal/report/noise_text.h"

namespace rinscal::app {

void print_table(const CalibrationResult& r, const std::optional<ImuErrors>& truth,
                 const AcceptanceResult& acceptance) {
  const CalibVector est = r.estimate.to_vector(), sig = r.sigma.to_vector();
  const CalibVector tru = truth ? truth->to_vector() : CalibVector::Zero();
  const char* change = acceptance.has_previous ? "change" : "";
  if (truth)
    std::printf("%-24s %12s %10s %12s %10s %7s  %-6s %10s  %s\n", "parameter", "estimate", "1-sigma", "truth",
                "error", "err/sig", "unit", change, "verdict");
  else
    std::printf("%-24s %12s %10s  %-6s %10s  %s\n", "parameter", "estimate", "1-sigma", "unit", change,
                "verdict");
  double sum_z2 = 0.0;
  int within3 = 0;
  for (int i = 0; i < kNumCalibParams; ++i) {
    const ParamUnit& u = calib_param_units()[i];
    const double k = u.si_per_unit;
    const ParamVerdict& v = acceptance.parameters[i];
    char delta[32] = "";
    if (v.change) std::snprintf(delta, sizeof delta, "%+10.5f", *v.change / k);
    const char* verdict = v.passed ? "PASS" : v.guard_decided ? "FAIL (guard band)" : "FAIL";
    if (truth) {
      const double z = (est[i] - tru[i]) / sig[i];
      sum_z2 += z * z;
      within3 += std::abs(z) <= 3.0;
      std::printf("%-24s %12.5f %10.5f %12.5f %10.5f %7.2f  %-6s %10s  %s\n", calib_param_names()[i],
                  est[i] / k, sig[i] / k, tru[i] / k, (est[i] - tru[i]) / k, z, u.unit, delta, verdict);
    } else {
      std::printf("%-24s %12.5f %10.5f  %-6s %10s  %s\n", calib_param_names()[i], est[i] / k, sig[i] / k,
                  u.unit, delta, verdict);
    }
  }
  if (truth)
    std::printf("summary: %d of %d parameters within 3 sigma of the truth, RMS(error/sigma) = %.2f\n",
                within3, kNumCalibParams, std::sqrt(sum_z2 / kNumCalibParams));
  // The biases' temperature coefficients (docs/filter.md, "Bias temperature"), when estimated.
  const BiasTemperatureResult& b = r.bias_temperature;
  if (!b.estimated) return;
  std::printf("bias-temperature coefficients about %.2f degC (the biases above are those there):\n",
              b.coefficients.reference_c);
  for (int i = 0; i < 6; ++i) {
    const bool gyro = i < 3;
    const double k = gyro ? units::deg_per_h(1.0) : units::ug(1.0);
    const double value = gyro ? b.coefficients.per_c.gyro_bias[i] : b.coefficients.per_c.accel_bias[i - 3];
    const double sigma = gyro ? b.sigma_per_c.gyro_bias[i] : b.sigma_per_c.accel_bias[i - 3];
    std::printf("%-24s %12.5f %10.5f  %-11s %s\n", calibration_state_name(idx::BIAS_TEMP + i), value / k,
                sigma / k, gyro ? "deg/h/degC" : "ug/degC",
                b.determined[i] ? "" : "not determined by the data");
  }
}

void print_acceptance(const AcceptanceResult& a, const std::string& limits_name) {
  std::printf("change limits against: %s\n", a.change_reason.c_str());
  if (a.certificate.judged) std::printf("station: %s\n", a.certificate.reason.c_str());
  if (!a.model_check_failed()) std::printf("model check: %s\n", model_check_summary(a.model_check).c_str());
  if (a.guard_band_sigma > 0.0) {
    std::string decided;
    for (int i = 0; i < kNumCalibParams; ++i)
      if (a.parameters[i].guard_decided)
        decided += std::string(decided.empty() ? "" : ", ") + calib_param_names()[i];
    std::printf(
        "guard band: %g sigma (a change limit is met where |change| + %g x 1-sigma is within it); %s\n",
        a.guard_band_sigma, a.guard_band_sigma,
        decided.empty() ? "it decided no row" : ("it decided " + decided).c_str());
  }
  if (a.passed) {
    std::printf("acceptance: ACCEPTED against %s\n", limits_name.c_str());
    return;
  }
  std::printf("acceptance: REJECTED against %s, %d parameter(s) failed%s%s%s\n", limits_name.c_str(),
              a.failed_count(), a.certificate.rejects ? ", the stand's certificate is not valid" : "",
              a.consistency_problems.empty() ? "" : ", the sigma is not consistent with the data",
              a.model_check_failed() ? ", the data show an effect the error model leaves out:" : ":");
  if (a.certificate.rejects) std::printf("  station: %s\n", a.certificate.reason.c_str());
  for (const std::string& p : a.consistency_problems) std::printf("  consistency: %s\n", p.c_str());
  if (a.model_check_failed()) std::printf("  model check: %s\n", a.model_check.reason.c_str());
  for (int i = 0; i < kNumCalibParams; ++i)
    if (!a.parameters[i].passed)
      std::printf("  %-24s FAIL: %s\n", calib_param_names()[i], a.parameters[i].reason.c_str());
}

void print_passes(const char* what, const CalibrationResult& r) {
  std::printf("%s, %zu passes:", what, r.passes.size());
  for (const PassSummary& p : r.passes)
    std::printf(" %s NIS %.2f (per row: velocity %.3f, position %.3f);",
                p.direction == TimeDirection::Forward ? "forward" : "reverse", p.mean_nis, p.velocity_nis(),
                p.position_nis());
  std::printf("\n");
}

LimitsOption limits_option(const Options& o) {
  LimitsOption l = o.isSet("limits")
                       ? LimitsOption{load_limits(o.text("limits")), read_text(o.text("limits")), {}}
                       : LimitsOption{default_limits(), default_limits_json(), {}};
  l.name = limits_name(l.limits, o.isSet("limits") ? o.text("limits") : std::string());
  return l;
}

std::optional<StationRecord> station_option(const Options& o) {
  if (!o.isSet("station-file")) return std::nullopt;
  return load_station(o.text("station-file"));
}

void check_report_folder(const Options& o) {
  if (!o.isSet("report")) return;
  const QFileInfo dir(QFileInfo(o.value("report")).absolutePath());
  if (!dir.isDir() || !dir.isWritable())
    throw Failure{kBadInput,
                  o.text("report") + ": cannot write (no writable folder " + str(dir.filePath()) + ")"};
}

QString report_language(const Options& o) {
  if (!o.isSet("language")) return QStringLiteral("en");
  const QString language = o.value("language");
  if (!report::languages().contains(language))
    throw Failure{kBadInput, "--language " + o.text("language") + ": unknown language (known: " +
                                 str(report::languages().join(QStringLiteral(", "))) + ")"};
  return language;
}

void write_pdf(const Options& o, bool verbose, const std::function<QString(const QString& filename)>& draw) {
  if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
    throw Failure{kInternalError, "--report needs the widget application (start rinscal with --report)"};
  QString err;
  {
    // Only while the report is drawn, so that the command line stays English.
    const report::LanguageScope language(report_language(o));
    err = draw(o.value("report"));
  }
  if (!err.isEmpty()) throw Failure{kBadInput, str(err)};
  if (verbose) std::printf("report written to %s\n", qPrintable(o.value("report")));
}

void write_report(report::CalibrationReportData data, const Options& o, bool verbose) {
  data.softwareVersion = QStringLiteral("rinscal ") + db::softwareVersion();
  data.softwareBuild = db::softwareBuild();
  data.createdUtc = QDateTime::currentDateTimeUtc();
  if (data.station.isEmpty())
    data.station = o.isSet("station") ? o.value("station") : QSysInfo::machineHostName();
  write_pdf(o, verbose, [&](const QString& filename) { return report::writeCalibrationPdf(data, filename); });
}

void ProgressLine::on_progress(const CalibrationProgress& p) {
  using namespace std::chrono;
  const auto now = steady_clock::now();
  const bool last = p.fraction >= 1.0;
  // Every pass gets its line, however fast it runs; within one, 4 a second.
  const bool new_pass = p.phase != phase_ || p.round != round_;
  if (printed_ && !last && !new_pass && now - last_ < milliseconds(250)) return;
  last_ = now;
  phase_ = p.phase;
  round_ = p.round;
  printed_ = true;
  const double elapsed_s = duration<double>(now - start_).count();
  const char* phase = p.phase == Phase::Alignment ? "alignment"
                      : p.phase == Phase::Reverse ? "reverse pass"
                                                  : "forward pass";
  const char* cr = terminal_ ? "\r" : "";
  const char* end = terminal_ ? "\x1b[K" : "\n";  // on a terminal: clear the rest of the line
  if (last) {
    const long s = std::lround(elapsed_s);
    std::fprintf(stderr, "%scalibrating: done, 100%%, in %ld:%02ld%s", cr, s / 60, s % 60, end);
  } else {
    char eta[32] = "ETA --:--";
    if (p.fraction > 0.01) {
      const long s = std::lround(elapsed_s * (1.0 - p.fraction) / p.fraction);
      std::snprintf(eta, sizeof eta, "ETA %ld:%02ld", s / 60, s % 60);
    }
    std::fprintf(stderr, "%scalibrating: %s, round %d/%d, %3.0f%%, %s, data t = %.0f s%s", cr, phase, p.round,
                 p.rounds, 100.0 * p.fraction, eta, p.data_time_s, end);
  }
  std::fflush(stderr);
}

void print_noise(const NoiseReport& noise) {
  const NoiseIdentification& id = noise.identified;
  std::printf("noise: ARW %.3g deg/sqrt(h) (%s), VRW %.3g ug/sqrt(Hz) (%s)\n",
              units::to_deg_per_sqrt_h(noise.gyro_arw_rad_sqrt_s),
              qPrintable(report::noiseOriginText(noise.gyro_origin)),
              units::to_ug_per_sqrt_hz(noise.accel_vrw_m_s_sqrt_s),
              qPrintable(report::noiseOriginText(noise.accel_origin)));
  if (id.dwells.empty()) {
    std::printf("noise: not identified: %s\n", id.reason.c_str());
    return;
  }
  std::printf(
      "noise: the data show ARW %.3g deg/sqrt(h), VRW %.3g ug/sqrt(Hz) (%.0f s of static dwells)%s%s\n",
      units::to_deg_per_sqrt_h(id.gyro_arw_rad_sqrt_s), units::to_ug_per_sqrt_hz(id.accel_vrw_m_s_sqrt_s),
      id.static_s, id.reason.empty() ? "" : "; ", id.reason.c_str());
}

std::string temperature_text(const SessionTemperature& t) {
  if (!t.known()) return "not in the log";
  char text[96];
  std::snprintf(text, sizeof text, "mean %.2f degC, span %.2f degC, rate %+.2f degC/h", t.mean_c, t.span_c(),
                t.rate_c_per_h);
  return text;
}

void print_temperature(const SessionTemperature& t) {
  std::printf("temperature: %s\n", temperature_text(t).c_str());
}

std::string read_text(const std::string& filename) {
  std::ifstream in(filename, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

QString operator_name(const Options& o) {
  return o.isSet("operator") ? o.value("operator") : db::loginName();
}

void open_archive(db::Archive& archive, const Options& o, const QString& location) {
  archive.setActor(operator_name(o));
  if (o.isSet("station")) archive.setStation(o.value("station"));
  const QString err = archive.open(location);
  if (!err.isEmpty()) throw Failure{kBadInput, str(err)};
}

void write_text(const std::string& text, const std::string& filename) {
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text) || !out.flush()) throw Failure{kBadInput, filename + ": cannot write"};
}

void write_history(const CalibrationResult& r, const std::string& filename) {
  std::ofstream out(filename, std::ios::trunc);
  if (!out) throw Failure{kBadInput, filename + ": cannot write"};
  out << "# rinscal-history 1: estimates and 1-sigma in the units of each column name\nt_s,pass,direction";
  for (int i = 0; i < kNumCalibParams; ++i)
    out << ',' << calib_param_names()[i] << '_' << calib_param_units()[i].unit;
  for (int i = 0; i < kNumCalibParams; ++i)
    out << ",sigma." << calib_param_names()[i] << '_' << calib_param_units()[i].unit;
  out << '\n';
  char buf[64];
  for (const HistoryPoint& h : r.history) {
    out << h.t_s << ',' << h.pass << ',' << (h.direction == TimeDirection::Forward ? "forward" : "reverse");
    for (int part = 0; part < 2; ++part)
      for (int i = 0; i < kNumCalibParams; ++i) {
        const double v =
            (part == 0 ? h.estimate : h.sigma)[idx::CALIB + i] / calib_param_units()[i].si_per_unit;
        std::snprintf(buf, sizeof buf, ",%.9g", v);
        out << buf;
      }
    out << '\n';
  }
  if (!out.flush()) throw Failure{kBadInput, filename + ": write failed"};
}

// --settings and --noise: the filter's settings and where its white noise
// comes from (rinscal/calibration/noise_identification.h has the precedence).
CalibrationSettings calibration_settings(const Options& o) {
  CalibrationSettings settings;
  if (o.isSet("settings")) {
    const LoadedSettings loaded = load_settings(o.text("settings"), settings);
    settings = loaded.settings;
    if (loaded.sets_gyro_arw != loaded.sets_accel_vrw)
      throw Failure{kBadInput,
                    o.text("settings") +
                        ": noise.gyro_arw_deg_sqrt_h and noise.accel_vrw_ug_sqrt_hz are set together"
                        " (the filter's noise comes from one place)"};
    if (loaded.sets_gyro_arw) settings.noise_origin = NoiseOrigin::Settings;
  }
  const QString noise = o.isSet("noise") ? o.value("noise") : QStringLiteral("auto");
  if (noise == QLatin1String("settings")) {
    if (settings.noise_origin != NoiseOrigin::Settings)
      throw Failure{kBadInput,
                    "--noise settings: give --settings FILE with noise.gyro_arw_deg_sqrt_h and"
                    " noise.accel_vrw_ug_sqrt_hz"};
  } else if (noise == QLatin1String("defaults")) {
    const FilterSettings defaults = default_filter_settings();
    settings.filter.gyro_arw_rad_sqrt_s = defaults.gyro_arw_rad_sqrt_s;
    settings.filter.accel_vrw_m_s_sqrt_s = defaults.accel_vrw_m_s_sqrt_s;
    settings.noise_origin = NoiseOrigin::Defaults;
    settings.identify_noise = false;
  } else if (noise != QLatin1String("auto")) {
    throw Failure{kBadInput, "--noise: expected auto, settings or defaults, got \"" + str(noise) + "\""};
  }
  return settings;
}

}  // namespace rinscal::app
