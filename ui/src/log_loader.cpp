#include "rinscal/ui/log_loader.h"

#include <QFile>
#include <QtConcurrent/QtConcurrentRun>

namespace rinscal::ui {

LogLoader::LogLoader(QObject* parent) : QObject(parent) {}

LogLoader::~LogLoader() = default;

void LogLoader::load(const QString& fileName) {
  if (loading_) cancel();
  loading_ = true;
  fileName_ = fileName;
  const int generation = ++generation_;
  Q_EMIT started(fileName);
  const std::string name = QFile::encodeName(fileName).toStdString();
  // The watcher lives as long as the read; results of abandoned reads are dropped.
  auto* watcher = new QFutureWatcher<LogLoadResult>(this);
  connect(watcher, &QFutureWatcher<LogLoadResult>::finished, this, [this, watcher, generation, fileName] {
    watcher->deleteLater();
    if (generation != generation_) return;  // cancelled or superseded
    loading_ = false;
    const LogLoadResult r = watcher->result();
    if (r.log)
      Q_EMIT loaded(fileName, r.log);
    else
      Q_EMIT failed(fileName, r.error);
  });
  watcher->setFuture(QtConcurrent::run([name]() -> LogLoadResult {
    try {
      return {std::make_shared<const ImuLog>(read_log(name)), QString()};
    } catch (const std::exception& e) {
      return {nullptr, QString::fromStdString(e.what())};
    }
  }));
}

void LogLoader::cancel() {
  if (!loading_) return;
  loading_ = false;
  ++generation_;
  Q_EMIT cancelled(fileName_);
}

}  // namespace rinscal::ui
