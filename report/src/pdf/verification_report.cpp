#include "rinscal/report/verification_report.h"

#include <algorithm>
#include <vector>

#include "page_document.h"
#include "report_text.h"
#include "rinscal/math/units.h"
#include "rinscal/report/convergence_plot.h"
#include "rinscal/report/noise_text.h"
#include "rinscal/report/verification_plot.h"
#include "rinscal/report/verification_text.h"
#include "value_text.h"

namespace rinscal::report {
namespace {

void verificationPlot(PageDocument& d, const VerificationReportData& r, VerificationPlot::Quantity quantity,
                      double height) {
  VerificationPlot plot(*r.compensated, *r.uncompensated, quantity);
  setPlotFontSize(plot, 7.0);
  d.plot(plot, kLeft, d.y, kContentW, height);
  d.y += height + 1.0;
}

void verificationFigures(PageDocument& d, const VerificationReportData& r) {
  d.heading(Report::tr("Figures"));
  const std::vector<Column> cols = {{Report::tr("Figure"), 86.0, Qt::AlignLeft},
                                    {Report::tr("With the parameters"), 44.0, Qt::AlignRight},
                                    {Report::tr("Uncompensated"), 44.0, Qt::AlignRight}};
  const double rowH = 4.4;
  d.tableHeader(cols, rowH);
  const VerificationSummary &c = r.compensated->summary, &u = r.uncompensated->summary;
  const auto row = [&](const QString& what, double a, double b, int decimals) {
    d.tableRow(cols, {what, number(a, decimals), number(b, decimals)}, rowH, PageDocument::font(8));
  };
  row(Report::tr("Radial error growth (nmi/h)"), units::to_nmi_per_h(c.drift_m_s),
      units::to_nmi_per_h(u.drift_m_s), 4);
  row(Report::tr("Noise-limited expectation, RMS (nmi/h)"), units::to_nmi_per_h(c.predicted_drift_m_s),
      units::to_nmi_per_h(u.predicted_drift_m_s), 4);
  if (c.with_calibration) {
    // The uncompensated navigation has no parameters, so no uncertainty of them.
    const auto withCalibration = [&](const QString& what, double a, int decimals) {
      d.tableRow(cols, {what, number(a, decimals), QStringLiteral("\u2014")}, rowH, PageDocument::font(8));
    };
    withCalibration(Report::tr("With the calibration's uncertainty, RMS (nmi/h)"),
                    units::to_nmi_per_h(c.with_calibration->drift_m_s), 4);
    withCalibration(Report::tr("Largest RMS radial error with it (m)"), c.with_calibration->max_radial_rms_m,
                    1);
  }
  row(Report::tr("Largest radial error (m)"), c.max_position_error_m, u.max_position_error_m, 1);
  row(Report::tr("Largest radial error (nmi)"), units::to_nmi(c.max_position_error_m),
      units::to_nmi(u.max_position_error_m), 3);
  row(Report::tr("Final radial error (m)"), c.final_position_error_m, u.final_position_error_m, 1);
  row(Report::tr("Largest horizontal velocity error (m/s)"), c.max_velocity_error_m_s,
      u.max_velocity_error_m_s, 3);
  row(Report::tr("Final heading error (arcsec)"), units::to_arcsec(c.final_heading_error_rad),
      units::to_arcsec(u.final_heading_error_rad), 1);
  row(Report::tr("Largest heading error (arcsec)"), units::to_arcsec(c.max_heading_error_rad),
      units::to_arcsec(u.max_heading_error_rad), 1);
  d.line(kLeft, d.y, kLeft + kContentW, d.y);
  d.y += 1.0;
  const double used =
      d.text(kLeft, d.y, kContentW, 12.0,
             Report::tr("Growth: least-squares slope through the origin of the radial error of the rotation "
                        "centre against time. Noise-limited: the same slope of the RMS radial error that "
                        "the fine alignment and the sensor white noise predict (propagated covariance); "
                        "with the calibration's uncertainty: with the parameters' sigma propagated too. "
                        "Heading against %1.")
                 .arg(r.compensated->attitude_from_log ? Report::tr("the base attitude the log declares")
                                                       : Report::tr("the attitude after the alignment")),
             PageDocument::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += used + 1.0;
}

}  // namespace

QString writeVerificationPdf(const VerificationReportData& r, const QString& filename) {
  if (!r.compensated || !r.uncompensated)
    return QStringLiteral("%1: no verification to report").arg(filename);
  QPdfWriter writer(filename);
  setUpA4(writer, Report::tr("Verification by free inertial navigation, unit ") + r.unitSerial,
          r.softwareVersion);
  {
    PageDocument d(writer,
                   {Report::tr("verification by free inertial navigation"), r.unitSerial, r.softwareVersion,
                    r.createdUtc},
                   1);
    if (!d.ok()) return QStringLiteral("%1: cannot write").arg(filename);
    d.title(Report::tr("Verification by free inertial navigation"),
            Report::tr("Fine alignment on the initial static dwell, then free inertial navigation with "
                       "rotation modulation"));
    const double drift = units::to_nmi_per_h(r.compensated->summary.drift_m_s);
    d.banner(r.verdict.passed,
             r.verdict.limit_m_s
                 ? Report::tr("radial error growth %1 nmi/h, limit %2 nmi/h.")
                       .arg(number(drift, 4), number(units::to_nmi_per_h(*r.verdict.limit_m_s), 4))
                 : Report::tr("radial error growth %1 nmi/h; the limits set no drift limit.")
                       .arg(number(drift, 4)),
             Report::tr("Limits: ") + r.limitsName);
    d.heading(Report::tr("Session"));
    const std::vector<std::pair<QString, QString>> rows = {
        {Report::tr("Unit serial"), r.unitSerial},
        {Report::tr("Operator"), r.operatorName},
        {Report::tr("Date and time"), dateTimeText(r.createdUtc)},
        {Report::tr("Site"), siteText(r.site)},
        {Report::tr("Log"), r.logName},
        {Report::tr("Parameters"), r.parametersName},
        // With the free navigation on one line: the consistency's sentence may need two.
        {Report::tr("Duration"), hms(r.durationS) + Report::tr(" at ") + number(r.rateHz, 0) +
                                     Report::tr(" Hz") + Report::tr("; free navigation ") +
                                     hms(r.compensated->summary.navigation_s)},
        {Report::tr("Alignment"),
         Report::tr("%1 s static; heading 1-sigma %2 arcsec, level %3 arcsec")
             .arg(number(r.compensated->alignment_s, 1))
             .arg(number(units::to_arcsec(r.compensated->alignment_heading_sigma_rad), 1))
             .arg(number(units::to_arcsec(r.compensated->alignment_level_sigma_rad), 2))},
        {Report::tr("Consistency"), consistencyText(r.consistency, *r.compensated)},
        {Report::tr("Sensor noise"),
         Report::tr("ARW %1 deg/√h (%2), VRW %3 ug/√Hz (%4), for the noise-limited expectation")
             .arg(number(units::to_deg_per_sqrt_h(r.compensated->noise.gyro_arw_rad_sqrt_s), 5))
             .arg(noiseOriginText(r.compensated->noise.gyro_origin))
             .arg(number(units::to_ug_per_sqrt_hz(r.compensated->noise.accel_vrw_m_s_sqrt_s), 1))
             .arg(noiseOriginText(r.compensated->noise.accel_origin))},
    };
    const double rowH = 4.7;
    for (const auto& [k, v] : rows) {
      d.text(kLeft, d.y, 34.0, rowH, k, PageDocument::font(8.5, true), kGrey, Qt::AlignLeft | Qt::AlignTop);
      const double used = d.text(kLeft + 36.0, d.y, kContentW - 36.0, 2.0 * rowH, v, PageDocument::font(8.5),
                                 kInk, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
      d.y += std::max(rowH, used);
    }
    verificationFigures(d, r);
    // The rest of the page, shared by the two figures and their headings.
    const double plotH = (kPageH - kBottom - 4.0 - d.y - 2.0 * 11.5) / 2.0;
    d.heading(Report::tr("Figure 1. Radial position error of the rotation centre"));
    verificationPlot(d, r, VerificationPlot::Quantity::RadialError, plotH);
    d.heading(Report::tr("Figure 2. Heading error"));
    verificationPlot(d, r, VerificationPlot::Quantity::Heading, plotH);
  }
  return writtenOrError(filename);
}

}  // namespace rinscal::report
