#include "device_job.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QEventLoop>
#include <cstdio>

#include "batch.h"
#include "rinscal/params_json.h"
#include "rinscal/ui/device_session.h"

namespace rinscal::app {

int runDeviceJob(const DeviceJob& job, const PrintTable& printTable, const WriteHistory& writeHistory) {
  using ui::DeviceSession;
  using State = ui::DeviceSessionProgress::State;
  QString err;
  const auto endpoint = ui::parseEndpoint(job.url, &err);
  if (!endpoint) {
    std::fprintf(stderr, "rinscal: --device %s\n", qPrintable(err));
    return kBadInput;
  }
  ui::DeviceSessionSettings s;
  std::optional<ImuErrors> truth;
  try {
    if (!job.pathFile.isEmpty()) s.path = load_path(job.pathFile.toStdString());
    for (const PathProblem& p : validate(s.path, default_gimbal_limits()))
      throw std::runtime_error("rotation path: " + p.message);
    if (!job.truthFile.isEmpty()) truth = load_params(job.truthFile.toStdString()).value;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rinscal: %s\n", e.what());
    return kBadInput;
  }
  s.endpoint = *endpoint;
  s.unitSerial = job.unitSerial;
  s.archivePath = job.dbFile;
  s.operatorName = job.operatorName;
  s.calibration = job.calibration;
  s.tcS = job.tcS;
  s.giveUpMs = static_cast<int>(job.giveUpS * 1000.0);
  s.autoStart = true;
  s.logFile = job.logFile.isEmpty()
                  ? QStringLiteral("device-%1.rlog")
                        .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss")))
                  : job.logFile;
  DeviceSession session(s);
  QObject::connect(&session, &DeviceSession::identified, &session,
                   [&](const QString& serial, const QString& model, double rateHz) {
                     if (job.verbose)
                       std::printf("device %s: unit %s (%s), %.0f Hz\n", qPrintable(job.url),
                                   qPrintable(serial), qPrintable(model), rateHz);
                   });
  QObject::connect(&session, &DeviceSession::message, &session, [&](const QString& text) {
    if (job.verbose) std::printf("device: %s\n", qPrintable(text));
    std::fflush(stdout);
  });
  double lastPrinted = -1e9;
  QObject::connect(&session, &DeviceSession::progressChanged, &session,
                   [&](const ui::DeviceSessionProgress& p) {
                     if (!job.verbose || p.dataTimeS - lastPrinted < 60.0) return;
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

  const ui::DeviceSessionProgress p = session.progress();
  const ui::LinkStats& l = p.link;
  if (job.verbose) {
    std::printf(
        "device session %s: %llu samples recorded to %s, %d gap(s) with %llu sample(s) missing "
        "(largest %.3f s)\n",
        qPrintable(ui::toString(p.state)), static_cast<unsigned long long>(p.samples),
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
                  qPrintable(job.dbFile));
  }
  if (p.state != State::Complete) {
    std::fprintf(stderr, "rinscal: device session %s: %s\n", qPrintable(ui::toString(p.state)),
                 qPrintable(session.endReason()));
    return kInternalError;
  }
  const CalibrationResult& r = session.result();
  try {
    if (job.verbose) {
      std::printf("backtracking calibration online, %zu passes:", r.passes.size());
      for (const PassSummary& ps : r.passes)
        std::printf(" %s NIS %.2f;", ps.direction == TimeDirection::Forward ? "forward" : "reverse",
                    ps.mean_nis);
      std::printf("\n");
      for (const std::string& w : r.warnings) std::printf("warning: %s\n", w.c_str());
      printTable(r, truth);
    }
    if (!job.jsonFile.isEmpty()) save_params({r.estimate, r.sigma}, job.jsonFile.toStdString());
    if (!job.historyFile.isEmpty()) writeHistory(r, job.historyFile.toStdString());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rinscal: %s\n", e.what());
    return kBadInput;
  }
  return kAccepted;
}

}  // namespace rinscal::app
