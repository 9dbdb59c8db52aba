#pragma once
// What a finished (or aborted) calibration run leaves in its archive
// session, and the one way it is stored there.

#include <optional>
#include <vector>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/db/archive.h"
#include "rinscal/io/document/params_json.h"

namespace rinscal::db {

// What a run leaves in its session.
struct ArchivedRun {
  ParameterSet estimate;
  std::optional<ImuErrors> truth;  // simulated sessions
  const std::vector<HistoryPoint>* history = nullptr;
  QString limitsJson, acceptanceJson;  // both empty: no acceptance stored (aborted runs)
  bool passed = false;
  SessionState state = SessionState::Complete;
  QString endReason;               // aborted or failed: why
  SessionTemperature temperature;  // CalibrationResult::temperature; stored when known()
};

// Parameter sets, history, acceptance, the temperature, then the final state; false with
// archive.lastError() on the first failure. The one rule for what becomes
// active, the same for the batch, the GUI and device sessions: the estimate of
// a complete run whose verdict passed (limits and consistency) becomes the
// unit's active set; every other estimate is kept inactive, for an explicit
// Archive::activateParameterSet ("Make active") to choose.
bool archiveRun(Archive& archive, qint64 sessionId, const ArchivedRun& run);
// That rule: whether archiveRun makes the run's estimate the unit's active set.
bool becomesActive(const ArchivedRun& run);

}  // namespace rinscal::db
