#pragma once
// The batch jobs, one file each in jobs/; batch.cpp dispatches to the first whose
// option is set, and to the calibration otherwise. Each returns the exit code
// (batch.h) and throws Failure or a file error for bad input.

#include "options.h"
#include "output.h"
#include "rinscal/calibration/path_design.h"

namespace rinscal::app {

int runShowPath(const Options& options);        // --show-path         (path_job.cpp)
int runListSessions(const Options& options);    // --list-sessions     (list_sessions_job.cpp)
int runAudit(const Options& options);           // --audit             (audit_job.cpp)
int runExportCsv(const Options& options);       // --export-csv        (export_csv_job.cpp)
int runAllan(const Options& options);           // --allan             (allan_job.cpp)
int runVerify(const Options& options);          // --verify            (verify_job.cpp)
int runThermal(const Options& options);         // --thermal           (thermal_job.cpp)
int runDeviceJob(const Options& options);       // --device            (device_job.cpp)
int runDbPush(const Options& options);          // --db-push           (push_job.cpp)
int runUnitHistory(const Options& options);     // --unit-history      (unit_history_job.cpp)
int runFleet(const Options& options);           // --fleet             (fleet_job.cpp)
int runDesignPath(const Options& options);      // --design-path       (design_job.cpp)
int runDesignCampaign(const Options& options);  // --design-campaign   (campaign_job.cpp)
int runThermalFit(const Options& options);      // --thermal-fit       (thermal_fit_job.cpp)
int runCalibration(const Options& options);     // --log / --simulate  (calibration_job.cpp)

// The path --design-path designs from the options (--duration or --shortest,
// --limits, --settings, --log, --seed, --progress), with the settings, noise
// and limits it was designed for (design_job.cpp); --design-campaign runs it too.
struct PathDesignRun {
  DesignSettings settings;
  NoiseReport noise;
  LimitsOption limits;
  PathDesign design;
};
PathDesignRun design_path_for(const Options& options);

}  // namespace rinscal::app
