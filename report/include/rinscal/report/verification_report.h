#pragma once
// The verification report: one A4 page for rinscal --batch --verify, in the
// acceptance report's layout (calibration_report.h): the drift limit's verdict, the
// session, the figures of the navigation with the parameters against the
// uncompensated one, and plots of the radial position error and the heading
// error over time. Needs a QApplication, never a display.

#include <QDateTime>
#include <QString>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/nav/earth.h"
#include "rinscal/verification/consistency.h"
#include "rinscal/verification/free_navigation.h"

namespace rinscal::report {

struct VerificationReportData {
  QString unitSerial, operatorName;
  QString softwareVersion;
  QDateTime createdUtc;
  Site site;
  QString logName, parametersName;
  double durationS = 0.0, rateHz = 0.0;
  const VerificationResult* compensated = nullptr;    // with the parameters
  const VerificationResult* uncompensated = nullptr;  // the nominal model
  DriftVerdict verdict;
  ConsistencyVerdict consistency;  // against the calibration's uncertainty
  QString limitsName;
};

// Writes the page; an empty string on success, else a message naming the file.
QString writeVerificationPdf(const VerificationReportData& data, const QString& filename);

}  // namespace rinscal::report
