#pragma once
// The calibration acceptance report: an A4 PDF (QPdfWriter + QPainter,
// vector figures rendered with QwtPlotRenderer) with the session header, the
// rotation path, the parameter table in the shape of the paper's Table 4
// with the verdict of each row, convergence plots, filter diagnostics, the
// sensor noise, a signature block and the traceability chain (station, stand,
// certificate, build and the SHA-256 of log, limits and settings).
// Needs a QApplication (the plots are widgets), never a display: the batch
// mode runs it on the "offscreen" platform. Text from users is drawn as
// plain text, never interpreted as markup.

#include <QDateTime>
#include <QString>
#include <optional>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/nav/earth.h"

namespace rinscal::report {

// One calibration session and its verdict, as the report shows them.
struct CalibrationReportData {
  QString unitSerial, operatorName, notes;
  QString softwareVersion;
  QDateTime createdUtc;
  Site site;
  QString logName, logSha256;  // SHA-256 empty when there is no file
  double durationS = 0.0, rateHz = 0.0;
  RotationPath path;
  Scheme scheme = Scheme::Backtracking;
  int rounds = 1;                             // of backtracking
  const CalibrationResult* result = nullptr;  // with its history
  AcceptanceResult acceptance;
  QString limitsName;
  std::optional<qint64> previousSession;  // the session of the active set compared with
  std::optional<qint64> sessionId;        // this run in the archive
  // The traceability page. The station (host) name, the stand when a station
  // record was given (its certificate's verdict is acceptance.certificate),
  // the build, and the SHA-256 of the limits text and of the settings as the
  // archive keeps them; empty: not known (a session archived before them).
  QString station;
  std::optional<StationRecord> stand;
  QString softwareBuild, limitsSha256, settingsSha256;
};

// Writes the report; an empty string on success, else a message naming the file.
QString writeCalibrationPdf(const CalibrationReportData& data, const QString& filename);

}  // namespace rinscal::report
