#pragma once
// The noise of the open log (identify_noise over its static dwells: Allan
// deviation and fitted terms, rinscal/calibration/noise_identification.h),
// computed on a worker thread (worker_thread.h) so that a long log keeps the
// window responsive. A new log abandons the analysis of the previous one: its
// result is dropped (a generation counter tells stale results).

#include <QObject>
#include <memory>

#include "rinscal/calibration/noise_identification.h"
#include "rinscal/io/log/imu_log.h"

namespace rinscal::ui {

// What identify_noise finds in the whole log, its samples taken as the
// calibrator takes them (to_increments), still windows below
// static_rate_threshold_rad_s (CalibrationSettings).
NoiseIdentification identifyLogNoise(const ImuLog& log, double static_rate_threshold_rad_s);

class NoiseAnalysis : public QObject {
  Q_OBJECT

 public:
  explicit NoiseAnalysis(QObject* parent = nullptr);
  ~NoiseAnalysis() override;  // the worker threads are children: they are waited for

  bool isRunning() const { return running_; }
  // The newest finished analysis; null while one runs or without a log.
  const std::shared_ptr<const NoiseIdentification>& identification() const { return current_; }

 public Q_SLOTS:
  // Null: no log (clears the result).
  void analyse(std::shared_ptr<const rinscal::ImuLog> log, double static_rate_threshold_rad_s);

 Q_SIGNALS:
  void started();
  // id null: cleared (no log).
  void finished(std::shared_ptr<const rinscal::NoiseIdentification> id);

 private:
  std::shared_ptr<const NoiseIdentification> current_;
  bool running_ = false;
  int generation_ = 0;
};

}  // namespace rinscal::ui

Q_DECLARE_METATYPE(std::shared_ptr<const rinscal::NoiseIdentification>)
