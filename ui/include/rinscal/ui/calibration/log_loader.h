#pragma once
// Reads an IMU log (native .rlog or CSV, core read_log) on a worker thread
// (worker_thread.h).
//
// read_log() has no progress callback and no way to stop it, so progress is
// indeterminate and cancel() abandons the read: the worker finishes on its
// own and its result is dropped (a generation counter tells stale results).
// Adding a callback to core for this alone was judged not worth the change.

#include <QObject>
#include <QString>
#include <memory>

#include "rinscal/io/imu_log.h"

namespace rinscal::ui {

struct LogLoadResult {
  std::shared_ptr<const ImuLog> log;  // null on error
  QString error;                      // the reader's message ("FILE:LINE: ...")
};

class LogLoader : public QObject {
  Q_OBJECT

 public:
  explicit LogLoader(QObject* parent = nullptr);
  ~LogLoader() override;
  bool isLoading() const { return loading_; }
  const QString& fileName() const { return fileName_; }

 public Q_SLOTS:
  void load(const QString& fileName);  // abandons a load in progress
  void cancel();

 Q_SIGNALS:
  void started(const QString& fileName);
  void loaded(const QString& fileName, std::shared_ptr<const rinscal::ImuLog> log);
  void failed(const QString& fileName, const QString& message);
  void cancelled(const QString& fileName);

 private:
  QString fileName_;
  bool loading_ = false;
  int generation_ = 0;
};

}  // namespace rinscal::ui
