#pragma once
// The unit history report (rinscal --batch --unit-history --report): in the
// acceptance report's layout, the sessions and the repeatability of every
// parameter, then each parameter's estimates over the sessions
// (UnitHistoryPlot). Needs a QApplication, never a display.

#include <QDateTime>
#include <QString>

#include "rinscal/db/unit_history.h"

namespace rinscal::report {

struct UnitHistoryReportData {
  QString unitSerial, archiveName, softwareVersion;
  QDateTime createdUtc;
  const db::ArchivedUnitHistory* history = nullptr;
};

// An empty string on success, else a message naming the file.
QString writeUnitHistoryPdf(const UnitHistoryReportData& data, const QString& filename);

}  // namespace rinscal::report
