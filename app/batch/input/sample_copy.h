#pragma once
// --save-log: the input samples as IMU CSV (.csv), NovAtel IMR (.imr) or
// native log (any other name); --save-gimbal-log: their encoder angles.
// Written sample by sample, as they stream in (job_input.h).

#include <optional>

#include "options.h"
#include "rinscal/io/log/gimbal_log.h"
#include "rinscal/io/log/imr.h"
#include "rinscal/io/log/imu_csv.h"
#include "rinscal/io/log/native_log.h"

namespace rinscal::app {

class SampleCopy {
 public:
  SampleCopy(const Options& o, const LogHeader& header);
  void append(const ImuSample& s);
  void close();

 private:
  std::optional<ImuCsvWriter> csv_;
  std::optional<ImrWriter> imr_;
  std::optional<NativeLogWriter> native_;
  std::optional<GimbalLogWriter> gimbal_;
};

}  // namespace rinscal::app
