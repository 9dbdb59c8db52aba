#include "rinscal/db/archive_run.h"

#include "rinscal/db/calibration_history.h"

namespace rinscal::db {

bool becomesActive(const ArchivedRun& run) {
  return run.state == SessionState::Complete && !run.acceptanceJson.isEmpty() && run.passed;
}

bool archiveRun(Archive& archive, qint64 sessionId, const ArchivedRun& run) {
  if (!archive.addParameterSet(sessionId, ParameterKind::Estimate, run.estimate, becomesActive(run)))
    return false;
  if (run.truth && !archive.addParameterSet(sessionId, ParameterKind::Truth, {*run.truth, std::nullopt}))
    return false;
  if (run.history && !archive.storeHistory(sessionId, historyTable(*run.history))) return false;
  if (!run.acceptanceJson.isEmpty() &&
      !archive.storeAcceptance(sessionId, run.limitsJson, run.passed, run.acceptanceJson))
    return false;
  if (run.temperature.known() && !archive.storeTemperature(sessionId, run.temperature)) return false;
  return archive.finishSession(sessionId, run.state, run.endReason);
}

}  // namespace rinscal::db
