// rinscal --batch --log FILE --export-csv OUT.csv: a log converted to IMU CSV.

#include "batch.h"
#include "jobs.h"
#include "rinscal/io/imu_csv.h"

namespace rinscal::app {

int runExportCsv(const Options& options) {
  if (!options.isSet("log")) throw Failure{kBadInput, "--export-csv converts a --log FILE"};
  write_imu_csv(read_log(options.text("log")), options.text("export-csv"));
  return kAccepted;
}

}  // namespace rinscal::app
