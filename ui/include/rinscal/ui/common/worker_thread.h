#pragma once
// Work off the GUI thread whose result comes back through a std::mutex.
//
// Debian's Qt is not built with ThreadSanitizer, so Qt's own locks (futexes),
// queued events and QFuture are invisible to it: a value they carry between
// threads looks like a race, and a real race would hide among those. Here the
// work starts with pthread_create and its result crosses a std::mutex, both of
// which it sees; Qt only says "done" (QThread::finished, carrying nothing).
// Anything a worker hands over while it runs goes the same way (a mutex in
// the owner, and a signal without arguments).

#include <QThread>
#include <functional>
#include <mutex>
#include <optional>
#include <utility>

namespace rinscal::ui {

template <typename Result>
class WorkerThread : public QThread {
 public:
  WorkerThread(std::function<Result()> work, QObject* parent) : QThread(parent), work_(std::move(work)) {}
  ~WorkerThread() override {
    wait();
    const std::lock_guard<std::mutex> lock(mutex_);  // the worker's last writes come before the members die
  }
  // After finished(): the result, once.
  Result take() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return std::move(*result_);
  }

 private:
  void run() override {
    Result r = work_();
    const std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(r);
  }
  std::function<Result()> work_;
  std::mutex mutex_;
  std::optional<Result> result_;
};

// Starts work() on a new thread, a child of `context` (whose destruction
// waits for it); done(result) runs in context's thread after work returns,
// then the thread is deleted.
template <typename Result, typename Done>
WorkerThread<Result>* startWorker(QObject* context, std::function<Result()> work, Done done) {
  auto* thread = new WorkerThread<Result>(std::move(work), context);
  QObject::connect(thread, &QThread::finished, context, [thread, done] {
    done(thread->take());
    thread->deleteLater();
  });
  thread->start();
  return thread;
}

}  // namespace rinscal::ui
