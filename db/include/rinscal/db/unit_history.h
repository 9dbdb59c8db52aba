#pragma once
// A unit's history as archived: every finished session with an estimate,
// oldest first, with its repeatability and control charts (core's
// unit_history).

#include <QList>
#include <optional>

#include "rinscal/calibration/unit_history.h"
#include "rinscal/db/archive.h"

namespace rinscal::db {

struct ArchivedUnitHistory {
  QList<SessionRecord> sessions;  // sessions[i] is history.sessions[i]; labels are the session ids
  UnitHistory history;
};

// A session's stored estimate as parameters; nothing, and why naming the
// session, when it is damaged.
std::optional<ParameterSet> storedEstimate(const ParameterSetRecord& set, QString* why);

// Accepted: the session's last acceptance result passed. Nothing, and why,
// when the archive cannot be read or a stored set is damaged; an unknown unit
// has an empty history.
std::optional<ArchivedUnitHistory> loadUnitHistory(const Archive& archive, const QString& unitSerial,
                                                   QString* why);

// An accepted session of a unit, as a fit over temperature (the thermal model)
// takes it: its estimate with sigma, and session.temperature.
struct AcceptedSession {
  SessionRecord session;
  ParameterSet estimate;
};
// The unit's accepted sessions (as loadUnitHistory counts them), oldest
// first; those whose log had no temperature too, with session.temperature
// not known(), for the caller to leave out or to count. Nothing, and why, as
// loadUnitHistory.
std::optional<QList<AcceptedSession>> acceptedSessionsWithTemperature(const Archive& archive,
                                                                      const QString& unitSerial,
                                                                      QString* why);

}  // namespace rinscal::db
