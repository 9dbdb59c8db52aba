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
// The inverse, by column name; empty when the table lacks one of those
// columns, but for timing.accel_delay: a history stored before the delay
// state (39 states) reads with the delay at 0, not estimated.
std::vector<HistoryPoint> historyPoints(const History& table);

}  // namespace rinscal::db
