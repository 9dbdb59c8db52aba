#pragma once
// Reads an IMU log on a worker thread (worker_thread.h): a native .rlog or
// IMU CSV as it is, any other log through an import profile (core read_log,
// the same LogReader either way).
//
// read_log() has no progress callback and no way to stop it, so progress is
// indeterminate and cancel() abandons the read: the worker finishes on its
// own and its result is dropped (a generation counter tells stale results).
// Adding a callback to core for this alone was judged not worth the change.

#include <QObject>
#include <QString>
#include <memory>
#include <optional>

#include "rinscal/io/log/imu_log.h"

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
  // The profile (and gimbal log) the log was read through; empty for a native log or IMU CSV.
  const std::optional<rinscal::LogImport>& import() const { return import_; }

 public Q_SLOTS:
  // Abandons a load in progress. With `import` the log is read through its
  // profile (and gimbal log), else as a native log or IMU CSV.
  void load(const QString& fileName, const std::optional<rinscal::LogImport>& import = std::nullopt);
  void cancel();

 Q_SIGNALS:
  void started(const QString& fileName);
  void loaded(const QString& fileName, std::shared_ptr<const rinscal::ImuLog> log);
  void failed(const QString& fileName, const QString& message);
  void cancelled(const QString& fileName);

 private:
  QString fileName_;
  std::optional<LogImport> import_;
  bool loading_ = false;
  int generation_ = 0;
};

}  // namespace rinscal::ui
