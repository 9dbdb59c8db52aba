// rinscal --batch --device URL: one complete calibration session on a live
// RINS (or rins-emulator), headless, in the main thread's event loop.
// Exit 0 complete, 2 bad input, 3 failed or aborted.

#include <QDateTime>
#include <QEventLoop>
#include <cstdio>

#include "batch.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/db/session_support.h"
#include "rinscal/device/device_session.h"
#include "rinscal/io/params_json.h"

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
  // The table shows the verdicts against the limits; the exit code of a
  // device session is the session's (docs: README, device sessions).
  const AcceptanceLimits limits =
      options.isSet("limits") ? load_limits(options.text("limits")) : default_limits();
  s.endpoint = *endpoint;
  s.unitSerial = options.value("unit");
  s.archivePath = options.value("db");
  s.operatorName = options.isSet("operator") ? options.value("operator") : db::loginName();
  if (options.isSet("rounds")) s.calibration.rounds = static_cast<int>(options.number("rounds", 1.0));
  if (options.isSet("tc")) s.tcS = options.number("tc", 0.0);
  s.autoStart = true;
  s.logFile = options.isSet("save-log")
                  ? options.value("save-log")
                  : QStringLiteral("device-%1.rlog")
                        .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss")));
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
      std::printf("archived as session %lld in %s\n", static_cast<long long>(*session.archiveSessionId()),
                  qPrintable(s.archivePath));
  }
  if (p.state != State::Complete) {
    std::fprintf(stderr, "rinscal: device session %s: %s\n", qPrintable(device::toString(p.state)),
                 qPrintable(session.endReason()));
    return kInternalError;
  }
  const CalibrationResult& r = session.result();
  if (verbose) {
    print_passes("backtracking calibration online", r);
    for (const std::string& w : r.warnings) std::printf("warning: %s\n", w.c_str());
    AcceptanceResult acceptance = evaluate_acceptance(limits, {r.estimate, r.sigma}, std::nullopt);
    require_consistency(acceptance, r.consistency.problems);
    print_noise(r.noise);
    print_table(r, truth, acceptance);
  }
  if (options.isSet("json")) save_params({r.estimate, r.sigma}, options.text("json"));
  if (options.isSet("history")) write_history(r, options.text("history"));
  return kAccepted;
}

}  // namespace rinscal::app
