#include "rinscal/ui/calibration/log_loader.h"

#include <QFile>

#include "rinscal/ui/common/worker_thread.h"

namespace rinscal::ui {

LogLoader::LogLoader(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<const ImuLog>>("std::shared_ptr<const rinscal::ImuLog>");
}

LogLoader::~LogLoader() = default;  // the reader threads are children: they are waited for

void LogLoader::load(const QString& fileName, const std::optional<LogImport>& import) {
  if (loading_) cancel();
  loading_ = true;
  fileName_ = fileName;
  import_ = import;
  const int generation = ++generation_;
  Q_EMIT started(fileName);
  const std::string name = QFile::encodeName(fileName).toStdString();
  // Each read has its own thread; results of abandoned reads are dropped.
  startWorker<LogLoadResult>(
      this,
      [name, import]() -> LogLoadResult {
        try {
          return {std::make_shared<const ImuLog>(import ? read_log(name, *import) : read_log(name)),
                  QString()};
        } catch (const std::exception& e) {
          return {nullptr, QString::fromStdString(e.what())};
        }
      },
      [this, generation, fileName](LogLoadResult r) {
        if (generation != generation_) return;  // cancelled or superseded
        loading_ = false;
        if (r.log)
          Q_EMIT loaded(fileName, r.log);
        else
          Q_EMIT failed(fileName, r.error);
      });
}

void LogLoader::cancel() {
  if (!loading_) return;
  loading_ = false;
  ++generation_;
  Q_EMIT cancelled(fileName_);
}

}  // namespace rinscal::ui
