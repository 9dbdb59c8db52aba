// rinscal --batch --device URL: one complete calibration session on a live
// RINS (or rins-emulator), headless, in the main thread's event loop.
// Exits like the other batch modes: 0 complete and accepted, 1 complete and
// rejected, 2 bad input, 3 failed or aborted.

#include <QEventLoop>
#include <QFileInfo>
#include <cstdio>

#include "batch.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/db/provenance.h"
#include "rinscal/db/sha256.h"
#include "rinscal/device/device_session.h"
#include "rinscal/io/document/noise_file.h"
#include "rinscal/io/document/params_json.h"

namespace rinscal::app {

int runDeviceJob(const Options& options) {
  using device::DeviceSession;
  using State = device::DeviceSessionProgress::State;
  if (options.isSet("simulate") || options.isSet("log"))
    throw Failure{kBadInput, "give exactly one input: --simulate, --log FILE or --device URL"};
  const QString url = options.value("device");
  const bool verbose = !options.isSet("quiet");
  QString err;
  const auto endpoint = device::parseEndpoint(url, &err);
  if (!endpoint) throw Failure{kBadInput, "--device " + str(err)};
  device::DeviceSessionSettings s;
  if (options.isSet("path")) s.path = load_path(options.text("path"));
  for (const PathProblem& p : validate(s.path, default_gimbal_limits()))
    throw Failure{kBadInput, "rotation path: " + p.message};
  std::optional<ImuErrors> truth;
  if (options.isSet("truth")) truth = load_params(options.text("truth")).value;
  const LimitsOption limits = limits_option(options);
  s.limits = limits.limits;
  s.limitsJson = QString::fromStdString(limits.text);
  s.limitsName = QString::fromStdString(limits.name);
  s.station = station_option(options);
  check_report_folder(options);
  s.endpoint = *endpoint;
  s.unitSerial = options.value("unit");
  s.archivePath = options.value("db");
  s.operatorName = operator_name(options);
  if (options.isSet("rounds")) s.calibration.rounds = static_cast<int>(options.number("rounds", 1.0));
  if (options.isSet("tc")) s.tcS = options.number("tc", 0.0);
  s.autoStart = true;
  s.logFile = options.value("save-log");  // empty: the archive's recordings folder
  DeviceSession session(s);
  QObject::connect(&session, &DeviceSession::identified, &session,
                   [&](const QString& serial, const QString& model, double rateHz) {
                     if (verbose)
                       std::printf("device %s: unit %s (%s), %.0f Hz\n", qPrintable(url), qPrintable(serial),
                                   qPrintable(model), rateHz);
                   });
  QObject::connect(&session, &DeviceSession::message, &session, [&](const QString& text) {
    if (verbose) std::printf("device: %s\n", qPrintable(text));
    std::fflush(stdout);
  });
  double lastPrinted = -1e9;
  QObject::connect(&session, &DeviceSession::progressChanged, &session,
                   [&](const device::DeviceSessionProgress& p) {
                     if (!verbose || p.dataTimeS - lastPrinted < 60.0) return;
                     lastPrinted = p.dataTimeS;
                     std::printf(
                         "device: t = %6.0f / %.0f s, %llu samples, %d gap(s), link %s, %.0f frames/s, "
                         "filter %.1f s behind\n",
                         p.dataTimeS, p.endS, static_cast<unsigned long long>(p.samples), p.timeGaps,
                         p.linkUp ? "up" : "down", p.link.framesPerSecond, p.calibration.behind_s);
                     std::fflush(stdout);
                   });
  QEventLoop loop;
  QObject::connect(&session, &DeviceSession::finished, &loop, &QEventLoop::quit);
  session.connectDevice();
  loop.exec();

  const device::DeviceSessionProgress p = session.progress();
  const device::LinkStats& l = p.link;
  if (verbose) {
    std::printf(
        "device session %s: %llu samples recorded to %s, %d gap(s) with %llu sample(s) missing "
        "(largest %.3f s)\n",
        qPrintable(device::toString(p.state)), static_cast<unsigned long long>(p.samples),
        qPrintable(session.settings().logFile), p.timeGaps, static_cast<unsigned long long>(p.missingSamples),
        p.largestGapS);
    std::printf(
        "link: %llu frames, %llu CRC errors, %llu garbage bytes, %llu oversize, %llu malformed, "
        "%llu sequence gaps (%llu frames missing), %d connection(s)%s%s\n",
        static_cast<unsigned long long>(l.frames), static_cast<unsigned long long>(l.crcErrors),
        static_cast<unsigned long long>(l.garbageBytes), static_cast<unsigned long long>(l.oversize),
        static_cast<unsigned long long>(l.malformed), static_cast<unsigned long long>(l.sequenceGaps),
        static_cast<unsigned long long>(l.missingFrames), l.connects,
        l.lastError.isEmpty() ? "" : ", last error: ", qPrintable(l.lastError));
    if (session.archiveSessionId())
      std::printf("archived as session %lld in %s%s\n", static_cast<long long>(*session.archiveSessionId()),
                  qPrintable(s.archivePath),
                  session.acceptance().passed && p.state == State::Complete
                      ? ", now the active parameter set of the unit"
                      : "");
  }
  if (p.state != State::Complete) {
    std::fprintf(stderr, "rinscal: device session %s: %s\n", qPrintable(device::toString(p.state)),
                 qPrintable(session.endReason()));
    return kInternalError;
  }
  const CalibrationResult& r = session.result();
  const AcceptanceResult& acceptance = session.acceptance();
  if (verbose) {
    print_passes("backtracking calibration online", r);
    for (const std::string& w : r.warnings) std::printf("warning: %s\n", w.c_str());
    print_noise(r.noise);
    print_temperature(r.temperature);
    if (session.previousSession())
      std::printf("compared with the active parameter set of unit %s (session %lld)\n",
                  session.header().unit_serial.c_str(), static_cast<long long>(*session.previousSession()));
    print_table(r, truth, acceptance);
    print_acceptance(acceptance, session.limitsName());
  }
  if (options.isSet("json"))
    write_text(add_noise_report(params_to_json({r.estimate, r.sigma}), r.noise), options.text("json"));
  if (options.isSet("acceptance"))
    write_text(acceptance_to_json(acceptance, session.limitsName(), r.noise), options.text("acceptance"));
  if (options.isSet("history")) write_history(r, options.text("history"));
  if (options.isSet("report")) {
    const QString logFile = session.settings().logFile;
    report::CalibrationReportData rd;
    rd.unitSerial = QString::fromStdString(session.header().unit_serial);
    rd.operatorName = s.operatorName;
    rd.notes = QStringLiteral("device %1").arg(url);
    rd.site = session.header().site;
    rd.logName = QFileInfo(logFile).fileName();
    rd.logSha256 = db::sha256Of(logFile);
    rd.durationS = p.dataTimeS;
    rd.rateHz = session.header().rate_hz;
    rd.path = session.settings().path;
    rd.scheme = session.settings().calibration.scheme;
    rd.rounds = session.settings().calibration.rounds;
    rd.result = &r;
    rd.acceptance = acceptance;
    rd.limitsName = QString::fromStdString(session.limitsName());
    rd.previousSession = session.previousSession();
    rd.sessionId = session.archiveSessionId();
    rd.stand = session.settings().station;
    rd.limitsSha256 = db::sha256OfText(session.settings().limitsJson);
    rd.settingsSha256 = db::sha256OfText(session.settingsJson());
    write_report(rd, options, verbose);
  }
  return acceptance.passed ? kAccepted : kRejected;
}

}  // namespace rinscal::app
