#pragma once
// A unit's history as archived: every finished session with an estimate,
// oldest first, with its repeatability (core's unit_history).

#include <QList>
#include <optional>

#include "rinscal/calibration/unit_history.h"
#include "rinscal/db/archive.h"

namespace rinscal::db {

struct ArchivedUnitHistory {
  QList<SessionRecord> sessions;  // sessions[i] is history.sessions[i]; labels are the session ids
  UnitHistory history;
};

// Accepted: the session's last acceptance result passed. Nothing, and why,
// when the archive cannot be read or a stored set is damaged; an unknown unit
// has an empty history.
std::optional<ArchivedUnitHistory> loadUnitHistory(const Archive& archive, const QString& unitSerial,
                                                   QString* why);

// The unit's accepted sessions whose estimate has a sigma, oldest first:
// what a thermal fit is computed over. Nothing, and why, as loadUnitHistory.
struct AcceptedSession {
  SessionRecord record;
  ParameterSet estimate;  // with sigma
};
std::optional<QList<AcceptedSession>> loadAcceptedSessions(const Archive& archive, const QString& unitSerial,
                                                           QString* why);

}  // namespace rinscal::db
