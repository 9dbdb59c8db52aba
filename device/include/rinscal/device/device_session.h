#pragma once
// A calibration session on a live RINS, usable headless (rinscal --batch
// --device) and from the GUI: connect, identify, start; then the path's
// gimbal commands go out at their times, every sample is recorded to a
// native log (crash-safe append, synced every second) and pushed to the
// online backtracking calibrator on a worker thread (paper Section 4). A lost
// link reconnects and resumes the same session, the interruption being a gap
// in the recording; a session that cannot be completed ends aborted, its log
// kept. Everything but the calibration runs in the thread that owns the object.

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/device/device_link.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/io/link/protocol.h"
#include "rinscal/io/log/imu_log.h"

namespace rinscal {
class NativeLogWriter;
namespace db {
class Archive;
}
}  // namespace rinscal

namespace rinscal::device {

struct DeviceSessionSettings {
  LinkEndpoint endpoint;
  RotationPath path = table2_path();  // step times are unit time tags (s since the stream started)
  QString unitSerial;                 // empty: the serial the unit reports
  // The recording (.rlog). Empty: the archive's recordings folder (or the
  // application data folder's without an archive), named after the unit and
  // the session's start; settings().logFile names it once started.
  QString logFile;
  QString archivePath;  // SQLite archive; empty: none
  QString operatorName;
  CalibrationSettings calibration;  // online and t_c are set by the session
  double tcS = 0.0;                 // reverse pass starts when the data reach t_c; 0: the end of the path
  int giveUpMs = 30000;             // link down this long while recording: the session is aborted
  bool autoStart = false;           // start as soon as the unit has identified itself
  bool useUnitNoise = true;         // filter noise from the unit's datasheet values (Identify)
  // The verdict of a complete session; limitsJson is archived with it
  // (empty: the shipped defaults' text).
  AcceptanceLimits limits = default_limits();
  QString limitsJson;
  QString limitsName;  // as the verdict names them; empty: the limits' own name
  // The stand and its certificate, archived with the session and judged on
  // the session's start date (judge_certificate); empty: none recorded.
  std::optional<StationRecord> station;
};

struct DeviceSessionProgress {
  enum class State { Idle, Connecting, Identified, Recording, Calibrating, Complete, Failed, Aborted };
  State state = State::Idle;
  bool linkUp = false;
  double dataTimeS = 0.0;  // newest sample recorded
  double endS = 0.0;       // end of the path
  quint64 samples = 0;     // recorded
  int stepsSent = 0, steps = 0;
  int timeGaps = 0;            // gaps in the recording
  quint64 missingSamples = 0;  // nominal samples missing in them
  double largestGapS = 0.0;
  quint64 outOfOrder = 0;  // samples refused for a time tag not after the last
  bool calibrating = false;
  CalibrationProgress calibration;  // phase, behind_s: how far the filter trails the data
  LinkStats link;
};
QString toString(DeviceSessionProgress::State state);

class DeviceSession : public QObject {
  Q_OBJECT

 public:
  using State = DeviceSessionProgress::State;
  explicit DeviceSession(DeviceSessionSettings settings, QObject* parent = nullptr);
  ~DeviceSession() override;  // stops the calibration and closes the log

  DeviceLink& link() { return link_; }
  const DeviceSessionSettings& settings() const { return settings_; }
  State state() const { return state_; }
  const std::optional<link::Identify>& identity() const { return identity_; }
  const LogHeader& header() const { return header_; }  // of the recording, once started
  DeviceSessionProgress progress() const;
  // After finished(): the calibration result (ok false when aborted or failed).
  const CalibrationResult& result() const { return result_; }
  const std::vector<LogGap>& gaps() const { return gaps_; }
  const QString& endReason() const { return endReason_; }
  std::optional<qint64> archiveSessionId() const { return archiveSession_; }
  // After a complete session: its verdict (settings().limits, the change against
  // the unit's active set before it, the consistency of its sigma). An accepted
  // estimate has become the unit's active set (db::archiveRun's rule).
  const AcceptanceResult& acceptance() const { return acceptance_; }
  const std::string& limitsName() const { return limitsName_; }
  // The archive made the estimate the unit's active set (accepted and archived).
  bool madeActive() const { return madeActive_; }
  std::optional<qint64> previousSession() const { return previousSession_; }
  // The settings the calibration runs with (rinscal-settings/1: the unit's
  // noise, online, t_c), as the archive keeps them; empty before the recording starts.
  const QString& settingsJson() const { return settingsJson_; }

 public Q_SLOTS:
  void connectDevice();
  // Starts recording and calibration; the unit must have identified itself.
  void start();
  // Chooses the recording before start() (the GUI picks it after identifying).
  void setRecording(const QString& logFile, const RotationPath& path, double tcS) {
    settings_.logFile = logFile;
    settings_.path = path;
    settings_.tcS = tcS;
  }
  // Chooses the limits before start() (the GUI's chooser may change after connecting).
  void setLimits(const AcceptanceLimits& limits, const QString& json, const QString& name) {
    settings_.limits = limits;
    settings_.limitsJson = json;
    settings_.limitsName = name;
  }
  // Ends the session as aborted (log kept, archived as aborted).
  void abort(const QString& reason);

 Q_SIGNALS:
  void stateChanged(rinscal::device::DeviceSessionProgress::State state);
  void identified(const QString& serial, const QString& model, double rateHz);
  void progressChanged(const rinscal::device::DeviceSessionProgress& progress);  // about 5 Hz
  void gimbalAngles(double t, double outerDeg, double innerDeg);                 // about 25 Hz
  void message(const QString& text);                                             // gaps, reconnects, refusals
  void finished(rinscal::device::DeviceSessionProgress::State state);
  // Internal: the calibration thread has returned (queued, carries nothing).
  void calibrationDone();

 private:
  void setState(State s);
  void onLinkConnected();
  void onLinkDisconnected(const QString& reason);
  void onFrames();
  void onSample(const link::Sample& m);
  void sendDueCommands();
  void endRecording();
  // Names the recording in the recordings folder; an error message, or empty.
  QString chooseRecording();
  void onCalibrationDone();
  void finish(State final, const QString& reason);
  void stopWorker();

  struct Observer : CalibrationObserver {
    mutable std::mutex mutex;
    CalibrationProgress last;
    void on_progress(const CalibrationProgress& p) override {
      std::lock_guard<std::mutex> lock(mutex);
      last = p;
    }
  };

  DeviceSessionSettings settings_;
  DeviceLink link_;
  State state_ = State::Idle;
  std::optional<link::Identify> identity_;
  LogHeader header_;
  std::unique_ptr<NativeLogWriter> writer_;
  std::unique_ptr<Calibrator> calibrator_;
  std::unique_ptr<db::Archive> archive_;
  std::optional<qint64> archiveSession_;
  std::optional<ImuErrors> previous_;  // the unit's active set when the session started
  std::optional<qint64> previousSession_;
  double previousTemperatureC_ = NAN;  // the mean of the session the previous set came from
  QDateTime startedUtc_;               // the recording's start: the session's, and the certificate's date
  QString settingsJson_;
  AcceptanceResult acceptance_;
  std::string limitsName_;
  bool madeActive_ = false;
  std::thread worker_;
  std::atomic<bool> stop_{false};
  Observer observer_;
  CalibrationResult result_;
  std::uint32_t sequence_ = 0, nextCommandId_ = 1;
  std::size_t nextStep_ = 0;
  double lastT_ = -1.0, dt_ = 0.0;
  quint64 samples_ = 0, missingSamples_ = 0, outOfOrder_ = 0;
  std::vector<LogGap> gaps_;
  double lastOuterRad_ = 0.0, lastInnerRad_ = 0.0, lastAngleT_ = 0.0;
  bool anglesDirty_ = false;
  QString endReason_;
  QTimer syncTimer_, progressTimer_, anglesTimer_, heartbeatTimer_, giveUpTimer_;
};

}  // namespace rinscal::device

Q_DECLARE_METATYPE(rinscal::device::DeviceSessionProgress)
Q_DECLARE_METATYPE(rinscal::device::DeviceSessionProgress::State)
