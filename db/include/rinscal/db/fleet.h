#pragma once
// The units of an archive as a lot (core's fleet_summary): each unit by its
// latest accepted session, the one whose calibration it ships with.

#include <QList>
#include <QStringList>
#include <optional>

#include "rinscal/calibration/fleet.h"
#include "rinscal/db/archive.h"

namespace rinscal::db {

struct ArchivedFleet {
  // The units counted, by serial: fleet.units[i] is units[i], its estimate
  // that of sessions[i].
  QList<UnitRecord> units;
  QList<SessionRecord> sessions;
  FleetSummary fleet;
  // The units (of the model) with no accepted session with a sigma, by serial.
  QList<UnitRecord> uncounted;
};

// The models the archive's units have, sorted; "" for units without one.
QStringList unitModels(const QList<UnitRecord>& units);

// Every unit, or those of one model, each by the newest (start time, then id)
// of its sessions that is finished, whose last acceptance result passed and
// whose last estimate has a sigma (as loadUnitHistory counts them). The
// sessions are read newest first a page at a time, three queries a page
// (sessions, their verdicts, the sets of the accepted ones), not per unit, and
// no further than the page where every unit has been found. Nothing, and why,
// when the archive cannot be read, a stored set is damaged or no unit has
// that model.
std::optional<ArchivedFleet> loadFleet(const Archive& archive, const std::optional<QString>& model,
                                       QString* why);

}  // namespace rinscal::db
