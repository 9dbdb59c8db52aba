#include "rinscal/ui/noise/noise_analysis.h"

#include "rinscal/io/store/sample_store.h"
#include "rinscal/ui/common/worker_thread.h"

namespace rinscal::ui {

NoiseIdentification identifyLogNoise(const ImuLog& log, double static_rate_threshold_rad_s) {
  SampleStore samples;
  for (const ImuSample& s : log.samples) samples.push(to_increments(log.header, s));
  return identify_noise(samples, samples.size(), static_rate_threshold_rad_s);
}

NoiseAnalysis::NoiseAnalysis(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<const NoiseIdentification>>(
      "std::shared_ptr<const rinscal::NoiseIdentification>");
}

NoiseAnalysis::~NoiseAnalysis() = default;

void NoiseAnalysis::analyse(std::shared_ptr<const ImuLog> log, double static_rate_threshold_rad_s) {
  const int generation = ++generation_;
  current_.reset();
  if (!log) {
    running_ = false;
    Q_EMIT finished(nullptr);
    return;
  }
  running_ = true;
  Q_EMIT started();
  // Each analysis has its own thread; results of abandoned ones are dropped.
  startWorker<std::shared_ptr<const NoiseIdentification>>(
      this,
      [log, static_rate_threshold_rad_s] {
        return std::make_shared<const NoiseIdentification>(
            identifyLogNoise(*log, static_rate_threshold_rad_s));
      },
      [this, generation](std::shared_ptr<const NoiseIdentification> id) {
        if (generation != generation_) return;  // superseded by a newer log
        running_ = false;
        current_ = std::move(id);
        Q_EMIT finished(current_);
      });
}

}  // namespace rinscal::ui
