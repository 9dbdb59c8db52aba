#pragma once
// The --log input of every job: the file read as it declares itself (native
// log, IMU CSV), or through --import-profile, with --gimbal-log for the
// angles. One reader (core's LogReader) for all, so every --log job reads
// the same formats.

#include <memory>

#include "options.h"
#include "rinscal/io/log/imu_log.h"
#include "rinscal/io/store/sample_store.h"

namespace rinscal::app {

// Failure (exit 2) for --gimbal-log without --import-profile; the reader's
// LogError or ImportProfileError (exit 2) for a file or profile at fault.
std::unique_ptr<LogReader> openLog(const Options& options);

// The whole --log into `samples` (empty), in rad and m/s (to_increments);
// its header in *header, the reader's warnings on stderr.
void readLogSamples(const Options& options, LogHeader* header, SampleStore& samples);

}  // namespace rinscal::app
