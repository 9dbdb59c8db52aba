#pragma once
// rinscal --batch --device URL: one complete calibration session on a live
// RINS (or rins-emulator), headless. Kept apart from batch.cpp so that
// batch.cpp only declares the option and calls runDeviceJob().

#include <QString>
#include <functional>
#include <optional>

#include "rinscal/calibrator.h"

namespace rinscal::app {

struct DeviceJob {
  QString url;         // tcp://HOST:PORT or serial:///dev/X?baud=N&parity=none
  QString pathFile;    // rinscal-path/1; empty: Table 2
  QString unitSerial;  // empty: the unit's
  QString dbFile;      // archive; empty: none
  QString operatorName;
  QString jsonFile;     // result (rinscal-params/1 with sigma)
  QString logFile;      // recording; empty: device-SERIAL-UTCTIME.rlog in the working directory
  QString truthFile;    // score against this truth
  QString historyFile;  // convergence history CSV
  CalibrationSettings calibration;
  double tcS = 0.0;       // 0: end of the path
  double giveUpS = 30.0;  // link down this long: the session is aborted
  bool verbose = true;
};

// The parameter table of the other batch modes (batch.cpp's print_table) and
// the history writer, passed in so that both modes print the same.
using PrintTable = std::function<void(const CalibrationResult&, const std::optional<ImuErrors>&)>;
using WriteHistory = std::function<void(const CalibrationResult&, const std::string&)>;

// Runs the session in the caller's (main) thread event loop; returns the
// batch exit code (0 complete, 2 bad input, 3 failed or aborted).
int runDeviceJob(const DeviceJob& job, const PrintTable& printTable, const WriteHistory& writeHistory);

}  // namespace rinscal::app
