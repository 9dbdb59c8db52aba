#include "rinscal/report/calibration_report.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "page_document.h"
#include "report_text.h"
#include "rinscal/math/units.h"
#include "rinscal/report/allan_plot.h"
#include "rinscal/report/calibration_text.h"
#include "rinscal/report/convergence_plot.h"
#include "rinscal/report/noise_text.h"
#include "value_text.h"

namespace rinscal::report {
namespace {

void verdictBanner(PageDocument& d, const CalibrationReportData& r) {
  const bool ok = r.acceptance.passed;
  const int failed = r.acceptance.failed_count();
  // A rejection on the data rather than the limits says where its reason is.
  QString onData;
  if (r.acceptance.model_check_failed())
    onData =
        Report::tr("the data show an effect the error model leaves out (model check, Sensor noise page).");
  else if (!r.acceptance.consistency_problems.empty())
    onData = Report::tr("the sigma is not consistent with the data (Sensor noise page).");
  const double k = r.acceptance.guard_band_sigma;
  const int decided = r.acceptance.guard_decided_count();
  const CertificateVerdict& c = r.acceptance.certificate;
  // Rejected on the stand alone: the certificate is the whole reason, not a
  // "0 of 30 parameters" line with a note under it.
  const bool onlyTheStand = !ok && c.rejects && failed == 0 && onData.isEmpty();
  QString detail;
  if (ok)
    detail = Report::tr("All %1 parameters within the acceptance limits.").arg(kNumCalibParams);
  else if (onlyTheStand)
    detail = Report::tr("Not accepted: the stand certificate %1 is not valid on %2 (due %3).")
                 .arg(QString::fromStdString(c.number), QString::fromStdString(c.session_date),
                      QString::fromStdString(c.due));
  else if (onData.isEmpty() && decided > 0)
    detail =
        Report::tr("%1 of %2 parameters outside the limits, %3 only by the guard band (rows FAIL Δ+%4σ).")
            .arg(failed)
            .arg(kNumCalibParams)
            .arg(decided)
            .arg(k);
  else if (onData.isEmpty())
    detail = Report::tr("%1 of %2 parameters outside the acceptance limits (rows marked FAIL).")
                 .arg(failed)
                 .arg(kNumCalibParams);
  else if (failed == 0)
    detail = Report::tr("Not accepted: %1").arg(onData);
  else
    detail = Report::tr("%1 of %2 parameters outside the limits, and %3")
                 .arg(failed)
                 .arg(kNumCalibParams)
                 .arg(onData);
  if (c.judged && c.state != CertificateState::Valid && !onlyTheStand)
    detail += QLatin1Char('\n') +
              (c.rejects ? Report::tr("Stand certificate %1 not valid on %2 (due %3): rejected.")
                         : Report::tr("Stand certificate %1 not valid on %2 (due %3): flagged."))
                  .arg(QString::fromStdString(c.number), QString::fromStdString(c.session_date),
                       QString::fromStdString(c.due));
  d.banner(ok, detail,
           Report::tr("Limits: ") + r.limitsName +
               (k > 0.0 ? Report::tr(", guard band %1σ on the change").arg(k) : QString()) +
               (r.acceptance.has_previous ? Report::tr("\nChange against the active set of session %1")
                                                .arg(r.previousSession.value_or(0))
                                          : Report::tr("\nNo previous active parameter set to compare")));
}

void sessionBlock(PageDocument& d, const CalibrationReportData& r) {
  d.heading(Report::tr("Session"));
  const QString sha = r.logSha256.isEmpty() ? dash() : r.logSha256;
  const QString shaKey = Report::tr("Log SHA-256"), notesKey = Report::tr("Notes");
  const std::vector<std::pair<QString, QString>> rows = {
      {Report::tr("Unit serial"), r.unitSerial},
      {Report::tr("Operator"), r.operatorName},
      {Report::tr("Date and time"), dateTimeText(r.createdUtc)},
      {Report::tr("Software"), r.softwareVersion},
      {Report::tr("Site"), siteText(r.site)},
      {Report::tr("Log file"), r.logName},
      {shaKey, sha},
      {Report::tr("Duration"), hms(r.durationS)},
      {Report::tr("Sample rate"), number(r.rateHz, 0) + QStringLiteral(" Hz")},
      {Report::tr("Scheme"), schemeText(r.scheme, r.rounds)},
      {Report::tr("Temperature"), temperatureText(r.result->temperature)},
      {Report::tr("Archive"),
       r.sessionId ? Report::tr("session %1").arg(*r.sessionId) : Report::tr("not archived")},
      {notesKey, r.notes.isEmpty() ? dash() : r.notes},
  };
  const QFont key = PageDocument::font(8.5, true), value = PageDocument::font(8.5);
  const QFont mono = PageDocument::font(7.8, false, true);
  const double rowH = 4.9;
  for (const auto& [k, v] : rows) {
    const bool isSha = k == shaKey;
    const bool isNotes = k == notesKey;
    d.text(kLeft, d.y, 34.0, rowH, k, key, kGrey, Qt::AlignLeft | Qt::AlignTop);
    const double used = d.text(kLeft + 36.0, d.y, kContentW - 36.0, isNotes ? 3 * rowH : rowH, v,
                               isSha ? mono : value, kInk, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
    d.y += std::max(rowH, std::min(used + 0.9, 3 * rowH));
  }
}

void pathBlock(PageDocument& d, const CalibrationReportData& r, std::size_t first, std::size_t count) {
  d.heading(first == 0 ? Report::tr("Rotation path: ") + QString::fromStdString(r.path.name)
                       : Report::tr("Rotation path (continued)"));
  const auto letters = attitude_letters_per_step(r.path);
  const std::vector<Column> cols = {{Report::tr("Step"), 14, Qt::AlignRight},
                                    {Report::tr("Start (s)"), 22, Qt::AlignRight},
                                    {Report::tr("Axis"), 20, Qt::AlignLeft},
                                    {Report::tr("Angle (°)"), 24, Qt::AlignRight},
                                    {Report::tr("Rate (°/s)"), 24, Qt::AlignRight},
                                    {Report::tr("Accel. (°/s²)"), 26, Qt::AlignRight},
                                    {Report::tr("Motion (s)"), 22, Qt::AlignRight},
                                    {Report::tr("Attitude after"), kContentW - 152, Qt::AlignCenter}};
  const double rowH = 4.3;
  d.tableHeader(cols, rowH + 0.6);
  const QFont f = PageDocument::font(7.8), mono = PageDocument::font(7.8, true, true);
  for (std::size_t row = first; row < first + count; ++row) {
    QStringList cells;
    if (row == 0) {
      cells = QStringList{QStringLiteral("0"),
                          QStringLiteral("0.0"),
                          Report::tr("start"),
                          dash(),
                          dash(),
                          dash(),
                          dash(),
                          QString::fromStdString(letters[0])};
    } else {
      const RotationStep& s = r.path.steps[row - 1];
      cells = QStringList{QString::number(row),
                          number(s.start_s, 1),
                          s.axis == GimbalAxis::Inner ? Report::tr("inner") : Report::tr("outer"),
                          QStringLiteral("%1%2")
                              .arg(s.angle_deg >= 0 ? QStringLiteral("+") : QString())
                              .arg(number(s.angle_deg, 1)),
                          number(s.rate_deg_s, 1),
                          number(s.accel_deg_s2, 1),
                          number(step_duration_s(s), 2),
                          QString::fromStdString(letters[row])};
    }
    if (row % 2 == 1) d.fill(kLeft, d.y, kContentW, rowH, kGroupFill);
    double x = kLeft;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      d.text(x + 1.2, d.y, cols[c].width - 2.4, rowH, cells[static_cast<int>(c)], c == 7 ? mono : f, kInk,
             int(cols[c].align | Qt::AlignVCenter));
      x += cols[c].width;
    }
    d.y += rowH;
  }
  d.line(kLeft, d.y, kLeft + kContentW, d.y, kInk, 0.25);
  d.y += 1.5;
  if (first + count == r.path.steps.size() + 1)
    d.text(kLeft, d.y, kContentW, 4.0,
           Report::tr("Session end %1 s. Attitude: where the IMU x, y, z axes point (E W N S U D), base "
                      "aligned with East-North-Up.")
               .arg(number(r.path.end_s, 0)),
           PageDocument::font(7), kGrey);
  d.y += 4.5;
}

void diagnosticsBlock(PageDocument& d, const CalibrationReportData& r) {
  d.heading(Report::tr("Filter diagnostics"));
  const std::vector<Column> cols = {{Report::tr("Pass"), 14, Qt::AlignRight},
                                    {Report::tr("Round"), 16, Qt::AlignRight},
                                    {Report::tr("Direction"), 26, Qt::AlignLeft},
                                    {Report::tr("Measurements"), 30, Qt::AlignRight},
                                    {Report::tr("Mean NIS (6 rows)"), 34, Qt::AlignRight},
                                    {Report::tr("Velocity rows"), 26, Qt::AlignRight},
                                    {Report::tr("Position rows"), 26, Qt::AlignRight},
                                    {QString(), kContentW - 172, Qt::AlignLeft}};
  const double rowH = 4.5;
  d.tableHeader(cols, rowH + 0.6);
  const QFont f = PageDocument::font(7.8);
  int i = 0;
  for (const PassSummary& p : r.result->passes) {
    const QStringList cells = {
        QString::number(++i),
        QString::number(p.round),
        p.direction == TimeDirection::Forward ? Report::tr("forward") : Report::tr("reverse"),
        QString::number(p.measurements),
        number(p.mean_nis, 2),
        number(p.velocity_nis(), 3),
        number(p.position_nis(), 3),
        QString()};
    d.tableRow(cols, cells, rowH, f);
  }
  d.line(kLeft, d.y, kLeft + kContentW, d.y, kInk, 0.25);
  d.y += 1.5;
  QString note =
      Report::tr(
          "Normalised innovation squared of the 6 measurement rows (velocity and position of the "
          "rotation centre) and, per row, z²/S: a consistent filter reads at most 1 per row. It reads "
          "well under 1 while the measurement noise is sized for a real base's vibration, as the defaults "
          "are (1 mm/s, 1 cm); sized down until a still base reads 1, the sigma becomes optimistic "
          "(docs/accuracy.md). Above 1.5 per row on average the sigma is not accepted. "
          "Alignment heading 1-sigma: %1°.")
          .arg(number(units::to_deg(r.result->alignment_heading_sigma_rad), 4));
  for (const std::string& w : r.result->warnings)
    note += Report::tr("\nWarning: ") + QString::fromStdString(w);
  d.y += d.text(kLeft, d.y, kContentW, 20.0, note, PageDocument::font(7), kGrey,
                Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += 2.0;
}

// The noise page: what the data's static dwells show (Allan deviation and
// the fitted terms), the noise the filter used and where it came from, and
// whether the sigma is consistent with the data.
void noiseBlock(PageDocument& d, const CalibrationReportData& r) {
  const NoiseReport& n = r.result->noise;
  const NoiseIdentification& id = n.identified;
  d.heading(Report::tr("Sensor noise"));
  QString text = Report::tr("The filter used ARW %1 deg/√h (%2) and VRW %3 ug/√Hz (%4). ")
                     .arg(QString::number(units::to_deg_per_sqrt_h(n.gyro_arw_rad_sqrt_s), 'g', 3),
                          noiseOriginText(n.gyro_origin),
                          QString::number(units::to_ug_per_sqrt_hz(n.accel_vrw_m_s_sqrt_s), 'g', 3),
                          noiseOriginText(n.accel_origin));
  text += id.dwells.empty() ? QString::fromStdString(id.reason) + QStringLiteral(".")
                            : Report::tr(
                                  "The data's %n static dwell(s), %1 s in all, show the terms below "
                                  "(overlapping Allan deviation, IEEE Std 952 / 1293; ± 1-sigma, “<” a "
                                  "term the curve does not show). ",
                                  nullptr, static_cast<int>(id.dwells.size()))
                                  .arg(number(id.static_s, 0));
  if (!id.reason.empty() && !id.dwells.empty())
    text += QString::fromStdString(id.reason) + QStringLiteral(". ");
  text += r.acceptance.consistency_problems.empty()
              ? Report::tr("Consistency: the sigma agrees with the data.")
              : Report::tr("Consistency: FAILED, the calibration is not accepted on its sigma:");
  for (const std::string& p : r.acceptance.consistency_problems)
    text += QStringLiteral("\n\u2022 ") + QString::fromStdString(p);
  if (r.acceptance.model_check.made)
    text += QStringLiteral("\n") + Report::tr("Model check (the data against the error model): %1")
                                       .arg(modelCheckText(r.acceptance.model_check));
  d.y += d.text(kLeft, d.y, kContentW, 30.0, text, PageDocument::font(7.8), kInk,
                Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += 2.0;
  if (id.dwells.empty()) return;
  const std::vector<Column> cols = {{Report::tr("Axis"), 18, Qt::AlignLeft},
                                    {Report::tr("White noise"), 38, Qt::AlignRight},
                                    {Report::tr("Bias instability"), 36, Qt::AlignRight},
                                    {Report::tr("Quantization"), 36, Qt::AlignRight},
                                    {Report::tr("Rate random walk"), 36, Qt::AlignRight},
                                    {QString(), kContentW - 164, Qt::AlignLeft}};
  const double rowH = 4.5;
  d.tableHeader(cols, rowH + 0.6);
  const QFont f = PageDocument::font(7.4);
  for (int a = 0; a < kNumNoiseAxes; ++a) {
    const int triad = a / 3;
    QStringList cells = {QStringLiteral("%1 %2").arg(triad == 0 ? "gyro" : "accel").arg(QChar("xyz"[a % 3]))};
    for (NoiseTermKind kind : kNoiseTermKinds) cells << noiseTermText(id.terms[a], kind, triad, true);
    cells << QString();
    d.tableRow(cols, cells, rowH, f);
  }
  d.line(kLeft, d.y, kLeft + kContentW, d.y, kInk, 0.25);
  d.y += 3.0;
  const double plotH = std::min(85.0, (kPageH - kBottom - d.y - 12.0) / 2.0);
  for (int triad = 0; triad < 2; ++triad) {
    AllanPlot plot(id, triad);
    setPlotFontSize(plot, 7.0);
    d.plot(plot, kLeft, d.y, kContentW, plotH - 2.0);
    d.y += plotH;
  }
  d.text(kLeft, d.y, kContentW, 5.0,
         Report::tr("Allan deviation of each axis with 1-sigma bars; dashed: the fitted terms."),
         PageDocument::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += 7.0;
}

// "PASS", or "FAIL" with what failed: \u03c3 (1-sigma above its limit), \u0394 (change above its limit),
// \u0394+k\u03c3 (the change within its limit, not with the guard band).
QString verdictText(const ParamVerdict& v, double k) {
  if (v.passed) return Report::tr("PASS");
  QString s = Report::tr("FAIL");
  if (v.sigma_failed) s += QStringLiteral(" \u03c3");
  if (v.guard_decided)
    s += QStringLiteral(" \u0394+%1\u03c3").arg(k);
  else if (v.change_failed)
    s += QStringLiteral(" \u0394");
  return s;
}

void parameterTable(PageDocument& d, const CalibrationReportData& r) {
  d.heading(Report::tr("Calibrated parameters"));
  const std::vector<Column> cols = {{Report::tr("Parameter"), 37, Qt::AlignLeft},
                                    {Report::tr("Unit"), 13, Qt::AlignLeft},
                                    {Report::tr("Estimate"), 21, Qt::AlignRight},
                                    {Report::tr("1-sigma"), 17, Qt::AlignRight},
                                    {Report::tr("Previous"), 18, Qt::AlignRight},
                                    {Report::tr("Change"), 17, Qt::AlignRight},
                                    {Report::tr("Limit"), 30, Qt::AlignLeft},
                                    {Report::tr("Verdict"), kContentW - 153, Qt::AlignCenter}};
  const double rowH = 4.25;
  d.tableHeader(cols, rowH + 1.0);
  const QFont f = PageDocument::font(7.6), bold = PageDocument::font(7.6, true),
              mono = PageDocument::font(7.4, false, true), group = PageDocument::font(7.6, true);
  int lastGroup = -1;
  for (int i : table4Order()) {
    const ParamUnit& u = calib_param_units()[i];
    const ParamVerdict& v = r.acceptance.parameters[i];
    if (static_cast<int>(u.group) != lastGroup) {
      lastGroup = static_cast<int>(u.group);
      d.fill(kLeft, d.y, kContentW, rowH, kGroupFill);
      d.text(kLeft + 1.2, d.y, kContentW, rowH, paramGroupTitle(u.group), group, kGrey);
      d.y += rowH;
    }
    // The cell whose limit is exceeded is red too, so the reason shows in the row.
    const bool sigmaFails = v.sigma_failed, changeFails = v.change_failed;
    const double k = u.si_per_unit;
    const QStringList cells = {QString::fromLatin1(calib_param_names()[i]),
                               QString::fromLatin1(u.unit),
                               formatUserValue(v.estimate / k, u.group),
                               formatUserValue(v.sigma / k, u.group),
                               v.previous ? formatUserValue(*v.previous / k, u.group) : dash(),
                               v.change ? formatUserValue(*v.change / k, u.group) : dash(),
                               formatLimit(v.limit, u.group),
                               verdictText(v, r.acceptance.guard_band_sigma)};
    double x = kLeft;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const bool verdict = c == 7;
      if (verdict)
        d.fill(x + 0.6, d.y + 0.35, cols[c].width - 1.2, rowH - 0.7, v.passed ? kPassFill : kFailFill);
      const bool exceeded = (c == 3 && sigmaFails) || (c == 5 && changeFails);
      d.text(x + 1.2, d.y, cols[c].width - 2.4, rowH, cells[static_cast<int>(c)],
             verdict || exceeded ? bold : (c == 0 ? mono : f),
             verdict ? (v.passed ? kPassInk : kFailInk) : (exceeded ? kFailInk : kInk),
             int(cols[c].align | Qt::AlignVCenter));
      x += cols[c].width;
    }
    d.y += rowH;
    d.line(kLeft, d.y, kLeft + kContentW, d.y, QColor(0xe0, 0xe0, 0xe0), 0.15);
  }
  d.line(kLeft, d.y, kLeft + kContentW, d.y, kInk, 0.25);
  d.y += 1.5;
  QString note = Report::tr(
      "1-sigma: the filter covariance after the first complete pass. Change: estimate minus the unit's "
      "active "
      "parameter set before this session. Limit: σ maximum 1-sigma, |Δ| maximum change (user units "
      "of the row). FAIL σ: the 1-sigma exceeds its limit; FAIL Δ: the change exceeds its limit; "
      "the "
      "exceeding value is printed in bold red.");
  if (r.acceptance.guard_band_sigma > 0.0)
    note += QLatin1Char(' ') +
            Report::tr(
                "Guard band %1σ: a change limit is met only where |Δ| + %1 × 1-sigma is within it; "
                "FAIL Δ+%1σ: the change alone is within its limit, not with the guard band.")
                .arg(r.acceptance.guard_band_sigma);
  d.y += d.text(kLeft, d.y, kContentW, 40.0, note, PageDocument::font(7), kGrey,
                Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += 2.0;
}

void signatureBlock(PageDocument& d, const CalibrationReportData& r) {
  d.heading(Report::tr("Sign-off"));
  const double w = (kContentW - 2 * 6.0) / 3.0, h = 27.0;
  const QString roles[3] = {Report::tr("Calibrated by"), Report::tr("Checked by (quality)"),
                            Report::tr("Released by")};
  for (int i = 0; i < 3; ++i) {
    const double x = kLeft + i * (w + 6.0);
    d.painter().setPen(QPen(kRule, d.px(0.25)));
    d.painter().setBrush(Qt::NoBrush);
    d.painter().drawRect(d.rect(x, d.y, w, h));
    d.text(x + 2.0, d.y + 1.0, w - 4.0, 4.5, roles[i], PageDocument::font(7.8, true), kInk);
    d.text(x + 2.0, d.y + 6.0, w - 4.0, 4.5, Report::tr("Name: ") + (i == 0 ? r.operatorName : QString()),
           PageDocument::font(7.8), kInk, Qt::AlignLeft | Qt::AlignVCenter);
    d.text(x + 2.0, d.y + 13.0, w - 4.0, 4.5, Report::tr("Signature:"), PageDocument::font(7.8), kGrey);
    d.line(x + 17.0, d.y + 17.0, x + w - 3.0, d.y + 17.0);
    d.text(x + 2.0, d.y + 20.5, w - 4.0, 4.5, Report::tr("Date:"), PageDocument::font(7.8), kGrey);
    d.line(x + 17.0, d.y + 24.5, x + w - 3.0, d.y + 24.5);
  }
  d.y += h + 2.0;
}

// The chain from the result back to what it rests on: the stand and its
// certificate, the program, and the hashes that pin the log, the limits and
// the settings (rinscal --batch --audit prints the same from the archive).
void traceabilityBlock(PageDocument& d, const CalibrationReportData& r) {
  d.heading(Report::tr("Traceability"));
  const auto orDash = [](const QString& s) { return s.isEmpty() ? dash() : s; };
  const CertificateVerdict& c = r.acceptance.certificate;
  QString stand = Report::tr("no station record"), resolution = dash(), certificate = dash(), state = dash();
  if (r.stand) {
    stand = QStringLiteral("%1 %2, ").arg(QString::fromStdString(r.stand->gimbal.make),
                                          QString::fromStdString(r.stand->gimbal.model)) +
            Report::tr("serial %1").arg(QString::fromStdString(r.stand->gimbal.serial));
    // As the data sheet gives it, not rounded to a fixed count of decimals.
    resolution = QString::number(r.stand->encoder_resolution_arcsec, 'g', 12) + QStringLiteral(" arcsec");
    certificate = Report::tr("%1, issued %2, due %3")
                      .arg(QString::fromStdString(r.stand->certificate.number),
                           QString::fromStdString(r.stand->certificate.issued),
                           QString::fromStdString(r.stand->certificate.due));
  }
  if (c.judged)
    state = c.state == CertificateState::Valid
                ? Report::tr("valid on %1").arg(QString::fromStdString(c.session_date))
            : c.state == CertificateState::Overdue
                ? Report::tr("OVERDUE on %1").arg(QString::fromStdString(c.session_date))
                : Report::tr("NOT YET ISSUED on %1").arg(QString::fromStdString(c.session_date));
  if (c.judged && c.state != CertificateState::Valid)
    state += c.rejects ? Report::tr(": the session is rejected")
                       : Report::tr(": flagged, not rejected by these limits");
  const std::vector<std::tuple<QString, QString, bool>> rows = {
      {Report::tr("Station"), orDash(r.station), false},
      {Report::tr("Gimbal / turntable"), stand, false},
      {Report::tr("Encoder resolution"), resolution, false},
      {Report::tr("Calibration certificate"), certificate, false},
      {Report::tr("Certificate status"), state, false},
      {Report::tr("Software"), orDash(r.softwareVersion), false},
      {Report::tr("Build"), orDash(r.softwareBuild), false},
      {Report::tr("Log SHA-256"), orDash(r.logSha256), true},
      {Report::tr("Limits SHA-256"), orDash(r.limitsSha256), true},
      {Report::tr("Settings SHA-256"), orDash(r.settingsSha256), true},
      {Report::tr("Archive"),
       r.sessionId ? Report::tr("session %1").arg(*r.sessionId) : Report::tr("not archived"), false},
  };
  const QFont key = PageDocument::font(8.5, true), value = PageDocument::font(8.5);
  const QFont mono = PageDocument::font(7.8, false, true);
  const double rowH = 4.9;
  for (const auto& [k, v, isSha] : rows) {
    d.text(kLeft, d.y, 50.0, rowH, k, key, kGrey, Qt::AlignLeft | Qt::AlignTop);
    d.text(kLeft + 52.0, d.y, kContentW - 52.0, rowH, v, isSha ? mono : value, kInk,
           Qt::AlignLeft | Qt::AlignTop);
    d.y += rowH;
  }
  d.y += 1.0;
  d.text(
      kLeft, d.y, kContentW, 9.0,
      Report::tr(
          "The SHA-256 of the limits and the settings are of the texts the archive keeps with the session; "
          "rinscal --batch --audit --db ARCHIVE --session N checks them, and the log, again."),
      PageDocument::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += 10.0;
}

void figureBlock(PageDocument& d, const CalibrationReportData& r, const ConvergenceFigure& fig, int number,
                 double height) {
  d.heading(Report::tr("Figure %1. Convergence: %2").arg(number).arg(fig.caption.toLower()));
  const double captionH = 5.0;
  const double each = (height - captionH - 12.0) / static_cast<double>(fig.plots.size());
  for (const auto& [title, params] : fig.plots) {
    ConvergencePlot plot(r.result->history, params, title);
    plot.setBaseFontSize(7.0);
    d.plot(plot, kLeft, d.y, kContentW, each - 2.0);
    d.y += each;
  }
  d.text(
      kLeft, d.y, kContentW, captionH,
      Report::tr("Estimate and ±1-sigma band over data time; solid: forward pass, dotted: reverse "
                 "pass (backtracking runs the reverse pass first, from the end of the data to its start)."),
      PageDocument::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += captionH + 2.0;
}

}  // namespace

QString writeCalibrationPdf(const CalibrationReportData& r, const QString& filename) {
  if (!r.result) return QStringLiteral("%1: no calibration result to report").arg(filename);
  QPdfWriter writer(filename);
  setUpA4(writer, Report::tr("IMU calibration acceptance report, unit ") + r.unitSerial, r.softwareVersion);

  // Page 1 holds the header and the first path rows; long paths continue on pages of their own.
  const std::size_t pathRows = r.path.steps.size() + 1;
  constexpr std::size_t kFirstPageRows = 20, kRowsPerPage = 48;
  const std::size_t extraPathPages =
      pathRows > kFirstPageRows ? (pathRows - kFirstPageRows + kRowsPerPage - 1) / kRowsPerPage : 0;
  const int pages = 1 + static_cast<int>(extraPathPages) + 1 + 2 + 1 + 1;
  {
    PageDocument d(
        writer,
        {Report::tr("IMU calibration acceptance report"), r.unitSerial, r.softwareVersion, r.createdUtc},
        pages);
    if (!d.ok()) return QStringLiteral("%1: cannot write").arg(filename);
    d.title(Report::tr("IMU calibration acceptance report"),
            Report::tr("Dual-axis RINS self-calibration, Li et al. (Sensors 2022, 22, 5036), 40 states with "
                       "the accelerometer delay"));
    verdictBanner(d, r);
    sessionBlock(d, r);
    std::size_t done = std::min(pathRows, kFirstPageRows);
    pathBlock(d, r, 0, done);
    while (done < pathRows) {
      d.newPage();
      const std::size_t n = std::min(pathRows - done, kRowsPerPage);
      pathBlock(d, r, done, n);
      done += n;
    }
    signatureBlock(d, r);
    d.newPage();
    parameterTable(d, r);
    diagnosticsBlock(d, r);
    // Two figures a page, the page shared in proportion to their plots.
    const auto& figs = convergenceFigures();
    const double usable = kPageH - kTop - kBottom - 14.0;
    for (std::size_t i = 0; i + 1 < figs.size(); i += 2) {
      d.newPage();
      const double n0 = static_cast<double>(figs[i].plots.size()) + 0.6,
                   n1 = static_cast<double>(figs[i + 1].plots.size()) + 0.6;
      figureBlock(d, r, figs[i], static_cast<int>(i + 1), usable * n0 / (n0 + n1));
      figureBlock(d, r, figs[i + 1], static_cast<int>(i + 2), usable * n1 / (n0 + n1));
    }
    d.newPage();
    noiseBlock(d, r);
    d.newPage();
    traceabilityBlock(d, r);
  }
  return writtenOrError(filename);
}

}  // namespace rinscal::report
