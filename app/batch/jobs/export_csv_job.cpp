// rinscal --batch --log FILE --export-csv OUT.csv: a log converted to IMU CSV.

#include "batch.h"
#include "input/job_input.h"
#include "jobs.h"
#include "rinscal/io/log/imu_csv.h"

namespace rinscal::app {

int runExportCsv(const Options& options) {
  if (!options.isSet("log")) throw Failure{kBadInput, "--export-csv converts a --log FILE"};
  const std::unique_ptr<LogReader> reader = openLog(options);
  ImuCsvWriter out(options.text("export-csv"), reader->header());
  std::vector<ImuSample> block;
  while (reader->next(block))
    for (const ImuSample& s : block) out.append(s);
  out.close();
  return kAccepted;
}

}  // namespace rinscal::app
