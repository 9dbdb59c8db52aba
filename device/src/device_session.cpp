#include "rinscal/device/device_session.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <algorithm>
#include <cctype>
#include <cmath>

#include "rinscal/db/archive.h"
#include "rinscal/db/archive_run.h"
#include "rinscal/db/provenance.h"
#include "rinscal/io/document/settings_file.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/math/units.h"
#include "rinscal/nav/sample_gap.h"
#include "rinscal/version.h"

namespace rinscal::device {

QString toString(DeviceSessionProgress::State s) {
  switch (s) {
    case DeviceSessionProgress::State::Idle:
      return QStringLiteral("idle");
    case DeviceSessionProgress::State::Connecting:
      return QStringLiteral("connecting");
    case DeviceSessionProgress::State::Identified:
      return QStringLiteral("identified");
    case DeviceSessionProgress::State::Recording:
      return QStringLiteral("recording");
    case DeviceSessionProgress::State::Calibrating:
      return QStringLiteral("calibrating");
    case DeviceSessionProgress::State::Complete:
      return QStringLiteral("complete");
    case DeviceSessionProgress::State::Failed:
      return QStringLiteral("failed");
    case DeviceSessionProgress::State::Aborted:
      return QStringLiteral("aborted");
  }
  return {};
}

DeviceSession::DeviceSession(DeviceSessionSettings settings, QObject* parent)
    : QObject(parent), settings_(std::move(settings)) {
  qRegisterMetaType<DeviceSessionProgress>();
  qRegisterMetaType<DeviceSessionProgress::State>();
  connect(&link_, &DeviceLink::connected, this, &DeviceSession::onLinkConnected);
  connect(&link_, &DeviceLink::disconnected, this, &DeviceSession::onLinkDisconnected);
  connect(&link_, &DeviceLink::framesReady, this, &DeviceSession::onFrames);
  connect(this, &DeviceSession::calibrationDone, this, &DeviceSession::onCalibrationDone,
          Qt::QueuedConnection);
  // Crash safety: whatever was received is on disk within a second.
  syncTimer_.setInterval(1000);
  connect(&syncTimer_, &QTimer::timeout, this, [this] {
    if (!writer_) return;
    try {
      writer_->sync();
    } catch (const std::exception& e) {
      abort(QStringLiteral("recording: %1").arg(QString::fromStdString(e.what())));
    }
  });
  progressTimer_.setInterval(200);
  connect(&progressTimer_, &QTimer::timeout, this, [this] { Q_EMIT progressChanged(progress()); });
  anglesTimer_.setInterval(40);
  connect(&anglesTimer_, &QTimer::timeout, this, [this] {
    if (!anglesDirty_) return;
    anglesDirty_ = false;
    Q_EMIT gimbalAngles(lastAngleT_, lastOuterRad_ / units::deg(1.0), lastInnerRad_ / units::deg(1.0));
  });
  heartbeatTimer_.setInterval(1000);
  connect(&heartbeatTimer_, &QTimer::timeout, this, [this] {
    link_.send(link::encode(link::Status{lastT_, 0, 0.0, 0.0, 0, sequence_}, sequence_));
    ++sequence_;
  });
  giveUpTimer_.setSingleShot(true);
  connect(&giveUpTimer_, &QTimer::timeout, this, [this] {
    abort(QStringLiteral("the link stayed down for %1 s").arg(settings_.giveUpMs / 1000.0));
  });
}

DeviceSession::~DeviceSession() {
  stopWorker();
  link_.close();
}

void DeviceSession::setState(State s) {
  if (state_ == s) return;
  state_ = s;
  Q_EMIT stateChanged(s);
}

DeviceSessionProgress DeviceSession::progress() const {
  DeviceSessionProgress p;
  p.state = state_;
  p.linkUp = link_.isConnected();
  p.dataTimeS = std::max(lastT_, 0.0);
  p.endS = settings_.path.end_s;
  p.samples = samples_;
  p.stepsSent = static_cast<int>(nextStep_);
  p.steps = static_cast<int>(settings_.path.steps.size());
  p.timeGaps = static_cast<int>(gaps_.size());
  p.missingSamples = missingSamples_;
  for (const LogGap& g : gaps_) p.largestGapS = std::max(p.largestGapS, g.length_s);
  p.outOfOrder = outOfOrder_;
  p.calibrating = worker_.joinable();
  {
    std::lock_guard<std::mutex> lock(observer_.mutex);
    p.calibration = observer_.last;
  }
  p.link = link_.stats();
  return p;
}

void DeviceSession::connectDevice() {
  setState(State::Connecting);
  progressTimer_.start();
  anglesTimer_.start();
  heartbeatTimer_.start();
  link_.open(settings_.endpoint);
}

void DeviceSession::onLinkConnected() {
  Q_EMIT message(QStringLiteral("connected to %1").arg(settings_.endpoint.toUrl()));
  giveUpTimer_.stop();
  link_.send(link::encode(
      link::Hello{link::kProtocolVersion, link::kProtocolVersion, std::string("rinscal ") + kVersion},
      sequence_++));
}

void DeviceSession::onLinkDisconnected(const QString& reason) {
  Q_EMIT message(
      QStringLiteral("link lost at t = %1 s: %2; reconnecting").arg(lastT_, 0, 'f', 3).arg(reason));
  if (state_ == State::Recording) giveUpTimer_.start(settings_.giveUpMs);
}

void DeviceSession::onFrames() {
  link::Frame f;
  while (link_.nextFrame(f)) {
    switch (f.type) {
      case link::MessageType::ImuSample:
        if (const auto m = link::decode_sample(f))
          onSample(*m);
        else
          link_.countMalformed();
        break;
      case link::MessageType::Identify: {
        const auto id = link::decode_identify(f);
        if (!id) {
          link_.countMalformed();
          break;
        }
        if (identity_ && id->serial != identity_->serial) {
          abort(QStringLiteral("another unit answered after the reconnection (%1, not %2)")
                    .arg(QString::fromStdString(id->serial), QString::fromStdString(identity_->serial)));
          return;
        }
        const bool first = !identity_;
        identity_ = *id;
        if (first) {
          Q_EMIT identified(QString::fromStdString(id->serial), QString::fromStdString(id->model),
                            id->rate_hz);
          setState(State::Identified);
          if (settings_.autoStart) start();
        } else if (state_ == State::Recording) {
          Q_EMIT message(
              QStringLiteral("reconnected; resuming the session at t = %1 s").arg(lastT_, 0, 'f', 3));
          link_.send(link::encode(link::Stream{true}, sequence_++));
          sendDueCommands();
        }
        break;
      }
      case link::MessageType::CommandAck:
        if (const auto a = link::decode_ack(f); a && a->state == link::AckState::Rejected)
          Q_EMIT message(QStringLiteral("command %1 refused by the unit: %2")
                             .arg(a->id)
                             .arg(QString::fromStdString(a->reason)));
        break;
      case link::MessageType::Error:
        if (const auto e = link::decode_error(f))
          Q_EMIT message(QStringLiteral("unit error %1: %2")
                             .arg(static_cast<int>(e->code))
                             .arg(QString::fromStdString(e->message)));
        break;
      case link::MessageType::Status: {
        if (const auto s = link::decode_status(f); s && state_ != State::Recording) {
          lastOuterRad_ = s->outer_rad;
          lastInnerRad_ = s->inner_rad;
          lastAngleT_ = s->t_s;
          anglesDirty_ = true;
        }
        break;
      }
      default:
        link_.countMalformed();
        break;
    }
    if (state_ == State::Aborted || state_ == State::Failed) return;
  }
  for (const link::SequenceGap& g : link_.takeGaps())
    if (state_ == State::Recording)
      Q_EMIT message(QStringLiteral("sequence gap after t = %1 s: %2 frame(s) missing")
                         .arg(lastT_, 0, 'f', 3)
                         .arg(g.missing()));
}

void DeviceSession::start() {
  if (state_ != State::Identified || !identity_) {
    Q_EMIT message(QStringLiteral("cannot start: the unit has not identified itself"));
    return;
  }
  const link::Identify& id = *identity_;
  header_ = LogHeader{};
  header_.rate_hz = id.rate_hz;
  header_.site = {id.latitude_rad, id.longitude_rad, id.height_m};
  header_.unit_serial = settings_.unitSerial.isEmpty() ? id.serial : settings_.unitSerial.toStdString();
  header_.raw_units = id.raw_units == link::RawUnits::Pulses ? "pulses" : "increments";
  header_.gyro_nominal_scale = id.gyro_nominal_scale;
  header_.accel_nominal_scale = id.accel_nominal_scale;
  header_.has_gimbal = id.has_encoders;
  header_.has_temperature = true;  // every ImuSample frame carries one
  // Metadata values carry no white space (rinscal-imu-csv 1 keeps them as tokens).
  auto token = [](std::string v) {
    for (char& c : v)
      if (std::isspace(static_cast<unsigned char>(c))) c = '_';
    return v.empty() ? std::string("-") : v;
  };
  header_.metadata = {{"source", "device"},
                      {"endpoint", token(settings_.endpoint.toUrl().toStdString())},
                      {"model", token(id.model)},
                      {"firmware", token(id.firmware)},
                      {"unit_reported_serial", token(id.serial)}};
  dt_ = 1.0 / id.rate_hz;
  CalibrationSettings cs = settings_.calibration;
  cs.online = true;
  cs.t_c_s = settings_.tcS > 0.0 ? settings_.tcS : settings_.path.end_s;
  // What the unit declares comes before what its data show, after the user's settings.
  if (settings_.useUnitNoise && id.gyro_arw_rad_sqrt_s > 0.0 && cs.noise_origin < NoiseOrigin::Unit) {
    cs.noise_origin = NoiseOrigin::Unit;
    cs.filter.gyro_arw_rad_sqrt_s = std::max(id.gyro_arw_rad_sqrt_s, 1e-9);
    cs.filter.accel_vrw_m_s_sqrt_s = std::max(id.accel_vrw_m_s_sqrt_s, 1e-7);
    cs.filter.gyro_quantum_rad = id.gyro_quantum_rad;
    cs.filter.accel_quantum_m_s = id.accel_quantum_m_s;
  }
  if (!settings_.archivePath.isEmpty()) {
    archive_ = std::make_unique<db::Archive>();
    const QString err = archive_->open(settings_.archivePath);
    if (!err.isEmpty()) {
      finish(State::Failed, err);
      return;
    }
    if (!settings_.operatorName.isEmpty()) archive_->setActor(settings_.operatorName);
    // What the verdict's change is measured against.
    if (const auto active = archive_->activeParameterSet(QString::fromStdString(header_.unit_serial))) {
      previous_ = active->parameters().value;
      previousSession_ = active->sessionId;
      if (const auto from = archive_->session(active->sessionId))
        previousTemperatureC_ = from->temperature.mean_c;
    }
  }
  startedUtc_ = QDateTime::currentDateTimeUtc();
  settingsJson_ = QString::fromStdString(settings_file_json(cs));
  if (settings_.logFile.isEmpty()) {
    const QString err = chooseRecording();
    if (!err.isEmpty()) {
      finish(State::Failed, err);
      return;
    }
  }
  try {
    writer_ = std::make_unique<NativeLogWriter>(settings_.logFile.toStdString(), header_,
                                                std::max<std::size_t>(1, std::lround(id.rate_hz)));
  } catch (const std::exception& e) {
    Q_EMIT message(QString::fromStdString(e.what()));
    finish(State::Failed, QString::fromStdString(e.what()));
    return;
  }
  if (archive_) {
    db::NewSession ns;
    ns.unitSerial = QString::fromStdString(header_.unit_serial);
    ns.operatorName = settings_.operatorName;
    ns.source = db::SessionSource::Device;
    ns.logPath = QFileInfo(settings_.logFile).absoluteFilePath();
    ns.rotationPathJson = QString::fromStdString(path_to_json(settings_.path));
    ns.settingsJson = settingsJson_;
    ns.softwareVersion = db::softwareVersion();
    ns.softwareBuild = db::softwareBuild();
    ns.limitsJson =
        settings_.limitsJson.isEmpty() ? QString::fromStdString(default_limits_json()) : settings_.limitsJson;
    if (settings_.station) ns.stationJson = QString::fromStdString(station_to_json(*settings_.station));
    ns.startedUtc = startedUtc_;
    ns.notes = QStringLiteral("device %1, %2, firmware %3")
                   .arg(settings_.endpoint.toUrl(), QString::fromStdString(id.model),
                        QString::fromStdString(id.firmware));
    archiveSession_ = archive_->createSession(ns);
    if (!archiveSession_) {
      finish(State::Failed, archive_->lastError());
      return;
    }
  }
  calibrator_ = std::make_unique<Calibrator>(header_.site, cs);
  stop_.store(false);
  worker_ = std::thread([this] {
    result_ = calibrator_->run(&observer_, &stop_);
    Q_EMIT calibrationDone();  // queued; the result crosses with the join (worker_thread.h)
  });
  setState(State::Recording);
  syncTimer_.start();
  link_.send(link::encode(link::Stream{true}, sequence_++));
}

QString DeviceSession::chooseRecording() {
  const QString folder = archive_ ? archive_->recordingsFolder()
                                  : QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                                        QStringLiteral("/recordings");
  if (!QDir().mkpath(folder)) return QStringLiteral("recordings folder %1: cannot create it").arg(folder);
  // The serial comes from the unit: only plain characters reach the file name.
  QString unit = QString::fromStdString(header_.unit_serial);
  for (QChar& c : unit)
    if (!(c.isLetterOrNumber() && c.unicode() < 128) && c != QLatin1Char('-') && c != QLatin1Char('.'))
      c = QLatin1Char('_');
  if (unit.isEmpty() || unit.startsWith(QLatin1Char('.'))) unit.prepend(QStringLiteral("unit"));
  const QString stem =
      QStringLiteral("%1/%2-%3")
          .arg(folder, unit, QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss")));
  QString name = stem + QStringLiteral(".rlog");
  for (int k = 2; QFileInfo::exists(name); ++k) name = QStringLiteral("%1-%2.rlog").arg(stem).arg(k);
  settings_.logFile = name;
  return {};
}

void DeviceSession::onSample(const link::Sample& m) {
  lastOuterRad_ = m.sample.outer_rad;
  lastInnerRad_ = m.sample.inner_rad;
  lastAngleT_ = m.sample.t_s;
  anglesDirty_ = m.sample.has_gimbal();
  if (state_ != State::Recording) return;
  ImuSample raw = m.sample;
  raw.temperature_c = m.temperature_cdeg / 100.0;
  if (raw.t_s <= lastT_) {
    ++outOfOrder_;
    return;
  }
  const double end = settings_.path.end_s;
  if (raw.t_s > end + 0.5 * dt_) {  // the stop was lost or late: the session is over
    endRecording();
    return;
  }
  const double last = lastT_ < 0.0 ? 0.0 : lastT_;
  if (is_gap(raw.t_s - last, dt_)) {
    LogGap g;
    g.after_t_s = last;
    g.length_s = raw.t_s - last;
    g.missing_samples = static_cast<std::size_t>(std::llround(g.length_s / dt_)) - 1;
    gaps_.push_back(g);
    missingSamples_ += g.missing_samples;
    if (g.missing_samples > 1 || gaps_.size() <= 20)
      Q_EMIT message(QStringLiteral("gap in the recording after t = %1 s: %2 s, %3 sample(s) missing")
                         .arg(g.after_t_s, 0, 'f', 3)
                         .arg(g.length_s, 0, 'f', 3)
                         .arg(g.missing_samples));
  }
  try {
    writer_->append(raw);
  } catch (const std::exception& e) {
    abort(QStringLiteral("recording: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  calibrator_->push(to_increments(header_, raw));
  lastT_ = raw.t_s;
  ++samples_;
  sendDueCommands();
  if (raw.t_s >= end - 0.5 * dt_) endRecording();
}

// Each path step goes out when the unit's time reaches its start (late after
// an outage: the unit then runs it when it arrives).
void DeviceSession::sendDueCommands() {
  const auto& steps = settings_.path.steps;
  while (link_.isConnected() && nextStep_ < steps.size() && steps[nextStep_].start_s <= lastT_ + 0.5 * dt_) {
    const RotationStep& s = steps[nextStep_];
    link::GimbalCommand c{nextCommandId_++, link::CommandAction::Rotate, s.axis, s.angle_deg, s.rate_deg_s,
                          s.accel_deg_s2};
    if (!link_.send(link::encode(c, sequence_++))) break;
    ++nextStep_;
  }
}

void DeviceSession::endRecording() {
  if (state_ != State::Recording) return;
  link_.send(link::encode(link::Stream{false}, sequence_++));
  syncTimer_.stop();
  giveUpTimer_.stop();
  try {
    writer_->close();
  } catch (const std::exception& e) {
    Q_EMIT message(QString::fromStdString(e.what()));
  }
  writer_.reset();
  calibrator_->finish();
  setState(State::Calibrating);
  if (!worker_.joinable()) onCalibrationDone();  // it has already ended
}

void DeviceSession::onCalibrationDone() {
  if (worker_.joinable()) worker_.join();
  if (state_ == State::Recording) {
    // The calibration ended before the data (it failed, e.g. no static dwell
    // at t_c): the recording goes on to the end of the path, then the
    // session fails with the reason (endRecording() calls this again).
    Q_EMIT message(QStringLiteral("calibration failed: %1; recording to the end of the path")
                       .arg(QString::fromStdString(result_.error)));
    return;
  }
  if (state_ != State::Calibrating) return;  // aborted meanwhile
  if (!result_.ok) {
    finish(State::Failed,
           QStringLiteral("calibration failed: %1").arg(QString::fromStdString(result_.error)));
    return;
  }
  finish(State::Complete, QString());
}

void DeviceSession::stopWorker() {
  if (!worker_.joinable()) return;
  stop_.store(true);
  if (calibrator_) calibrator_->finish();
  worker_.join();
}

void DeviceSession::abort(const QString& reason) {
  if (state_ == State::Complete || state_ == State::Failed || state_ == State::Aborted) return;
  finish(State::Aborted, reason);
}

void DeviceSession::finish(State final, const QString& reason) {
  endReason_ = reason;
  stopWorker();
  if (writer_) {
    try {
      writer_->close();
    } catch (const std::exception& e) {
      Q_EMIT message(QString::fromStdString(e.what()));
    }
    writer_.reset();
  }
  if (final != State::Complete) result_.ok = false;
  if (final == State::Complete) {
    acceptance_ = judge_calibration(settings_.limits, result_,
                                    ChangeReference{previous_, previousTemperatureC_, {}, NAN});
    if (settings_.station)
      judge_certificate(acceptance_, settings_.limits, *settings_.station,
                        startedUtc_.date().toString(Qt::ISODate).toStdString());
    limitsName_ =
        !settings_.limitsName.isEmpty() ? settings_.limitsName.toStdString() : limits_name(settings_.limits);
  }
  if (archive_ && archiveSession_) {
    const db::SessionState st = final == State::Complete  ? db::SessionState::Complete
                                : final == State::Aborted ? db::SessionState::Aborted
                                                          : db::SessionState::Failed;
    bool ok = true;
    if (final == State::Complete) {
      db::ArchivedRun run;
      run.estimate = {result_.estimate, result_.sigma};
      run.history = &result_.history;
      run.temperature = result_.temperature;
      run.limitsJson = settings_.limitsJson.isEmpty() ? QString::fromStdString(default_limits_json())
                                                      : settings_.limitsJson;
      run.acceptanceJson =
          QString::fromStdString(acceptance_to_json(acceptance_, limitsName_, result_.noise));
      run.passed = acceptance_.passed;
      run.state = st;
      ok = db::archiveRun(*archive_, *archiveSession_, run);
      madeActive_ = ok && db::becomesActive(run);
    } else {
      ok = archive_->finishSession(*archiveSession_, st, reason);
    }
    if (!ok) Q_EMIT message(QStringLiteral("archive: %1").arg(archive_->lastError()));
  }
  syncTimer_.stop();
  giveUpTimer_.stop();
  heartbeatTimer_.stop();
  if (link_.isConnected() && final != State::Complete)
    link_.send(link::encode(link::Stream{false}, sequence_++));
  link_.close();
  if (!reason.isEmpty()) Q_EMIT message(reason);
  setState(final);
  Q_EMIT progressChanged(progress());
  progressTimer_.stop();
  Q_EMIT finished(final);
}

}  // namespace rinscal::device
