#pragma once
// The calibrator's convergence history as an archive History table and back,
// so a past session's plots are redrawn without recomputing.

#include <vector>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/db/archive.h"

namespace rinscal::db {

// Columns: t_s, pass, reverse (1 or 0), then x.<state> and sigma.<state> for
// the 40 states in docs/design.md §4.2 order (the last, timing.accel_delay, s), SI.
History historyTable(const std::vector<HistoryPoint>& points);
// The inverse; an empty vector when the table does not have those columns
// (a history stored before the delay state had 39: it reads as none).
std::vector<HistoryPoint> historyPoints(const History& table);

}  // namespace rinscal::db
