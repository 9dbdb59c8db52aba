#include "log_input.h"

#include <cstdio>

#include "batch.h"
#include "rinscal/io/log/import_profile.h"

namespace rinscal::app {

std::unique_ptr<LogReader> openLog(const Options& o) {
  const std::string log = o.text("log");
  if (o.isSet("gimbal-log") && !o.isSet("import-profile"))
    throw Failure{
        kBadInput,
        "--gimbal-log FILE needs --import-profile PROFILE.json (its gimbal_log section is the layout)"};
  if (!o.isSet("import-profile")) return std::make_unique<LogReader>(log);
  LogImport import{load_import_profile(o.text("import-profile")), o.text("gimbal-log")};
  return std::make_unique<LogReader>(log, import);
}

void readLogSamples(const Options& o, LogHeader* header, SampleStore& samples) {
  const std::unique_ptr<LogReader> reader = openLog(o);
  *header = reader->header();
  std::vector<ImuSample> block;
  while (reader->next(block))
    for (const ImuSample& s : block) samples.push(to_increments(*header, s));
  for (const std::string& w : reader->warnings()) std::fprintf(stderr, "rinscal: warning: %s\n", w.c_str());
}

}  // namespace rinscal::app
