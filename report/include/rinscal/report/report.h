#pragma once
// The acceptance report: an A4 PDF (QPdfWriter + QPainter, vector figures
// rendered with QwtPlotRenderer) with the session header, the rotation path,
// the parameter table in the shape of the paper's Table 4 with the verdict of
// each row, convergence plots, filter diagnostics and a signature block.
// Needs a QApplication (the plots are widgets), never a display: the batch
// mode runs it on the "offscreen" platform. Text from users is drawn as
// plain text, never interpreted as markup.

#include <QDateTime>
#include <QString>
#include <optional>
#include <vector>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/nav/earth.h"

namespace rinscal::report {

struct ReportData {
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
};

// "backtracking, 3 round(s)" or "traditional (one forward pass)", in the
// language installed (language.h).
QString schemeText(Scheme scheme, int rounds);

// A value in user units as the report prints it (fixed decimals per group:
// 5 for gyro bias in deg/h, 3 for every other group).
QString formatUserValue(double value_user, ParamGroup group);

// param_group_title() in the language installed (language.h): "Gyro bias", "陀螺零偏".
QString paramGroupTitle(ParamGroup group);

// Parameter indices in the row order of the paper's Table 4: gyro, then
// accelerometer, then lever arms; state order inside a group.
std::vector<int> table4Order();

// A limit as the report prints it: "σ ≤ 0.01; |Δ| ≤ 0.02" in the group's unit, "—" for none.
QString formatLimit(const ParamLimit& limit, ParamGroup group);

// Writes the report; an empty string on success, else a message naming the file.
QString writeReportPdf(const ReportData& data, const QString& filename);

}  // namespace rinscal::report
