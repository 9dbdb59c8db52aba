#include "rinscal/report/report.h"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_renderer.h>
#include <qwt_scale_engine.h>
#include <qwt_series_data.h>
#include <qwt_text.h>

#include <QFileInfo>
#include <QFont>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <cmath>
#include <vector>

#include "report_text.h"
#include "rinscal/math/units.h"
#include "rinscal/report/allan_plot.h"
#include "rinscal/report/convergence_plot.h"
#include "rinscal/report/noise_text.h"
#include "rinscal/report/unit_history_plot.h"
#include "rinscal/report/unit_history_report.h"
#include "rinscal/report/verification_plot.h"
#include "rinscal/report/verification_report.h"

namespace rinscal::report {
namespace {

constexpr double kPageW = 210.0, kPageH = 297.0;  // A4, mm
constexpr double kLeft = 18.0, kRight = 18.0, kTop = 14.0, kBottom = 14.0;
constexpr double kContentW = kPageW - kLeft - kRight;

const QColor kInk(0x20, 0x20, 0x20), kGrey(0x6b, 0x6b, 0x6b), kRule(0xb0, 0xb0, 0xb0),
    kHeadFill(0xe9, 0xec, 0xef), kGroupFill(0xf5, 0xf6, 0xf7);
const QColor kPassInk(0x1b, 0x6e, 0x2e), kPassFill(0xe3, 0xf2, 0xe6), kFailInk(0xa3, 0x16, 0x16),
    kFailFill(0xfb, 0xe3, 0xe3);

const char* const kFontFamily = "DejaVu Sans";

QString dash() { return QStringLiteral("\u2014"); }

QString number(double v, int decimals) { return QString::number(v, 'f', decimals); }

// In the reader's locale, in the form the translation gives; UTC always.
QString dateTimeText(const QDateTime& utc) {
  return QLocale().toString(utc, Report::tr("yyyy-MM-dd HH:mm:ss 'UTC'", "date format (QDateTime)"));
}

// A column of a table: caption, width (mm) and alignment.
struct Column {
  QString caption;
  double width;
  Qt::Alignment align;
};

// Draws on A4 pages in millimetres; keeps the page count for the footer.
class Document {
 public:
  Document(QPdfWriter& writer, const ReportData& data, int pages,
           QString title = Report::tr("IMU calibration acceptance report"))
      : writer_(writer), data_(data), pages_(pages), title_(std::move(title)), painter_(&writer) {
    scale_ = writer.resolution() / 25.4;
    if (!painter_.isActive()) return;  // cannot write the file: ok() says so
    painter_.setRenderHint(QPainter::Antialiasing, true);
    painter_.setRenderHint(QPainter::TextAntialiasing, true);
    beginPage();
  }
  ~Document() {
    if (painter_.isActive()) finishPage();
  }

  bool ok() const { return painter_.isActive(); }
  QPainter& painter() { return painter_; }
  double px(double mm) const { return mm * scale_; }
  QRectF rect(double x, double y, double w, double h) const { return {px(x), px(y), px(w), px(h)}; }
  double y = kTop;  // where the next block starts (mm)
  int page() const { return page_; }

  static QFont font(double points, bool bold = false, bool mono = false) {
    QFont f;
    // DejaVu has no Chinese: after it the family the installed language
    // adds to the application font (language.h). Qt embeds the glyphs used of each.
    f.setFamilies(QStringList{QString::fromLatin1(mono ? "DejaVu Sans Mono" : kFontFamily)} +
                  QGuiApplication::font().families());
    f.setPointSizeF(points);
    f.setBold(bold);
    // No ligatures: "fi" stays two letters, so serials and names copy and search as typed.
    f.setStyleStrategy(QFont::PreferNoShaping);
    return f;
  }
  // Height of one line of `f`, mm.
  double lineHeight(const QFont& f) { return QFontMetricsF(f, &writer_).height() / scale_; }

  // Plain text (never markup) in a box; returns the height used (mm).
  double text(double x, double y, double w, double h, const QString& s, const QFont& f,
              const QColor& c = kInk, int flags = Qt::AlignLeft | Qt::AlignVCenter) {
    painter_.setFont(f);
    painter_.setPen(c);
    QRectF used;
    painter_.drawText(rect(x, y, w, h), flags, s, &used);
    return used.height() / scale_;
  }
  void line(double x0, double y0, double x1, double y1, const QColor& c = kRule, double width_mm = 0.2) {
    painter_.setPen(QPen(c, px(width_mm)));
    painter_.drawLine(QPointF(px(x0), px(y0)), QPointF(px(x1), px(y1)));
  }
  void fill(double x, double y, double w, double h, const QColor& c) {
    painter_.fillRect(rect(x, y, w, h), c);
  }

  void heading(const QString& s) {
    y += 3.0;
    text(kLeft, y, kContentW, 6.0, s, font(11.5, true));
    y += 6.5;
    line(kLeft, y, kLeft + kContentW, y, kInk, 0.3);
    y += 2.0;
  }

  // A header row and rows of cells; returns nothing, advances y. `cellInk`
  // and `cellFill` (optional) colour single cells.
  void tableHeader(const std::vector<Column>& cols, double rowH) {
    fill(kLeft, y, kContentW, rowH, kHeadFill);
    double x = kLeft;
    for (const Column& c : cols) {
      text(x + 1.2, y, c.width - 2.4, rowH, c.caption, font(7.5, true), kInk,
           int(c.align | Qt::AlignVCenter));
      x += c.width;
    }
    y += rowH;
    line(kLeft, y, kLeft + kContentW, y, kInk, 0.25);
  }  // One row of plain cells, each in its column's alignment.
  void tableRow(const std::vector<Column>& cols, const QStringList& cells, double rowH, const QFont& f) {
    double x = kLeft;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      text(x + 1.2, y, cols[c].width - 2.4, rowH, cells[static_cast<int>(c)], f, kInk,
           int(cols[c].align | Qt::AlignVCenter));
      x += cols[c].width;
    }
    y += rowH;
  }

  void newPage() {
    finishPage();
    writer_.newPage();
    ++page_;
    beginPage();
  }

 private:
  void beginPage() {
    y = kTop;
    text(kLeft, y, kContentW * 0.6, 4.5, QStringLiteral("RINScal \u00b7 ") + title_, font(7.5), kGrey);
    text(kLeft + kContentW * 0.4, y, kContentW * 0.6, 4.5, Report::tr("Unit %1").arg(data_.unitSerial),
         font(7.5), kGrey, Qt::AlignRight | Qt::AlignVCenter);
    y += 5.0;
    line(kLeft, y, kLeft + kContentW, y);
    y += 4.0;
  }
  void finishPage() {
    const double fy = kPageH - kBottom;
    line(kLeft, fy - 1.0, kLeft + kContentW, fy - 1.0);
    text(kLeft, fy, kContentW * 0.75, 4.5,
         Report::tr("%1 · generated %2").arg(data_.softwareVersion, dateTimeText(data_.createdUtc)), font(7),
         kGrey);
    text(kLeft + kContentW * 0.5, fy, kContentW * 0.5, 4.5,
         Report::tr("Page %1 of %2").arg(page_).arg(pages_), font(7), kGrey,
         Qt::AlignRight | Qt::AlignVCenter);
  }

  QPdfWriter& writer_;
  const ReportData& data_;
  int pages_;
  QString title_;
  QPainter painter_;
  double scale_ = 1.0;  // device pixels per mm
  int page_ = 1;
};

QString hms(double s) {
  const long t = std::lround(s);
  return Report::tr("%1 s (%2:%3:%4)")
      .arg(number(s, 1))
      .arg(t / 3600)
      .arg((t / 60) % 60, 2, 10, QLatin1Char('0'))
      .arg(t % 60, 2, 10, QLatin1Char('0'));
}

QString siteText(const Site& s) {
  const double lat = units::to_deg(s.latitude_rad), lon = units::to_deg(s.longitude_rad);
  return Report::tr("%1° %2, %3° %4, height %5 m")
      .arg(number(std::abs(lat), 4), lat >= 0 ? QStringLiteral("N") : QStringLiteral("S"))
      .arg(number(std::abs(lon), 4), lon >= 0 ? QStringLiteral("E") : QStringLiteral("W"))
      .arg(number(s.height_m, 1));
}

// A verdict banner: colour AND the word, a line of detail under it, and a
// grey note on the right.
void banner(Document& d, bool ok, const QString& detail, const QString& note) {
  const double h = 17.0;
  d.fill(kLeft, d.y, kContentW, h, ok ? kPassFill : kFailFill);
  d.painter().setPen(QPen(ok ? kPassInk : kFailInk, d.px(0.5)));
  d.painter().setBrush(Qt::NoBrush);
  d.painter().drawRect(d.rect(kLeft, d.y, kContentW, h));
  d.text(kLeft + 5.0, d.y + 1.5, 70.0, 9.0, ok ? Report::tr("ACCEPTED") : Report::tr("REJECTED"),
         Document::font(17, true), ok ? kPassInk : kFailInk);
  d.text(kLeft + 5.0, d.y + 10.0, kContentW - 10.0, 5.5, Report::tr("Overall verdict: ") + detail,
         Document::font(8.5), kInk);
  d.text(kLeft + 75.0, d.y + 1.5, kContentW - 80.0, 9.0, note, Document::font(8), kGrey,
         Qt::AlignRight | Qt::AlignVCenter);
  d.y += h + 2.0;
}

void verdictBanner(Document& d, const ReportData& r) {
  const bool ok = r.acceptance.passed;
  const int failed = r.acceptance.failed_count();
  const QString detail =
      ok ? Report::tr("All %1 parameters within the acceptance limits.").arg(kNumCalibParams)
         : Report::tr("%1 of %2 parameters outside the acceptance limits (rows marked FAIL).")
               .arg(failed)
               .arg(kNumCalibParams);
  banner(d, ok, detail,
         Report::tr("Limits: ") + r.limitsName +
             (r.acceptance.has_previous ? Report::tr("\nChange against the active set of session %1")
                                              .arg(r.previousSession.value_or(0))
                                        : Report::tr("\nNo previous active parameter set to compare")));
}

void sessionBlock(Document& d, const ReportData& r) {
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
      {Report::tr("Archive"),
       r.sessionId ? Report::tr("session %1").arg(*r.sessionId) : Report::tr("not archived")},
      {notesKey, r.notes.isEmpty() ? dash() : r.notes},
  };
  const QFont key = Document::font(8.5, true), value = Document::font(8.5);
  const QFont mono = Document::font(7.8, false, true);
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

void pathBlock(Document& d, const ReportData& r, std::size_t first, std::size_t count) {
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
  const QFont f = Document::font(7.8), mono = Document::font(7.8, true, true);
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
           Document::font(7), kGrey);
  d.y += 4.5;
}

void diagnosticsBlock(Document& d, const ReportData& r) {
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
  const QFont f = Document::font(7.8);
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
  d.y += d.text(kLeft, d.y, kContentW, 20.0, note, Document::font(7), kGrey,
                Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += 2.0;
}

// The noise page: what the data's static dwells show (Allan deviation and
// the fitted terms), the noise the filter used and where it came from, and
// whether the sigma is consistent with the data.
void noiseBlock(Document& d, const ReportData& r) {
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
  d.y += d.text(kLeft, d.y, kContentW, 30.0, text, Document::font(7.8), kInk,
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
  const QFont f = Document::font(7.4);
  for (int a = 0; a < kNumNoiseAxes; ++a) {
    const int triad = a / 3;
    QStringList cells = {QStringLiteral("%1 %2").arg(triad == 0 ? "gyro" : "accel").arg(QChar("xyz"[a % 3]))};
    for (NoiseTermKind kind : kNoiseTermKinds) cells << noiseTermText(id.terms[a], kind, triad, true);
    cells << QString();
    d.tableRow(cols, cells, rowH, f);
  }
  d.line(kLeft, d.y, kLeft + kContentW, d.y, kInk, 0.25);
  d.y += 3.0;
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
  const double plotH = std::min(85.0, (kPageH - kBottom - d.y - 12.0) / 2.0);
  for (int triad = 0; triad < 2; ++triad) {
    AllanPlot plot(id, triad);
    setPlotFontSize(plot, 7.0);
    const QRectF target = d.rect(kLeft, d.y, kContentW, plotH - 2.0);
    plot.resize(static_cast<int>(kContentW / 25.4 * 96.0), static_cast<int>((plotH - 2.0) / 25.4 * 96.0));
    plot.replot();
    renderer.render(&plot, &d.painter(), target);
    d.y += plotH;
  }
  d.text(kLeft, d.y, kContentW, 5.0,
         Report::tr("Allan deviation of each axis with 1-sigma bars; dashed: the fitted terms."),
         Document::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += 7.0;
}

// "PASS", or "FAIL" with what failed: \u03c3 (1-sigma above its limit), \u0394 (change above its limit).
QString verdictText(const ParamVerdict& v, bool sigmaFails, bool changeFails) {
  if (v.passed) return Report::tr("PASS");
  QString s = Report::tr("FAIL");
  if (sigmaFails) s += QStringLiteral(" \u03c3");
  if (changeFails) s += QStringLiteral(" \u0394");
  return s;
}

void parameterTable(Document& d, const ReportData& r) {
  d.heading(Report::tr("Calibrated parameters"));
  const std::vector<Column> cols = {{Report::tr("Parameter"), 37, Qt::AlignLeft},
                                    {Report::tr("Unit"), 13, Qt::AlignLeft},
                                    {Report::tr("Estimate"), 21, Qt::AlignRight},
                                    {Report::tr("1-sigma"), 17, Qt::AlignRight},
                                    {Report::tr("Previous"), 21, Qt::AlignRight},
                                    {Report::tr("Change"), 18, Qt::AlignRight},
                                    {Report::tr("Limit"), 30, Qt::AlignLeft},
                                    {Report::tr("Verdict"), kContentW - 157, Qt::AlignCenter}};
  const double rowH = 4.25;
  d.tableHeader(cols, rowH + 1.0);
  const QFont f = Document::font(7.6), bold = Document::font(7.6, true),
              mono = Document::font(7.4, false, true), group = Document::font(7.6, true);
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
    const bool sigmaFails = v.limit.max_sigma && !(v.sigma <= *v.limit.max_sigma);
    const bool changeFails = v.limit.max_change && v.change && !(std::abs(*v.change) <= *v.limit.max_change);
    const double k = u.si_per_unit;
    const QStringList cells = {QString::fromLatin1(calib_param_names()[i]),
                               QString::fromLatin1(u.unit),
                               formatUserValue(v.estimate / k, u.group),
                               formatUserValue(v.sigma / k, u.group),
                               v.previous ? formatUserValue(*v.previous / k, u.group) : dash(),
                               v.change ? formatUserValue(*v.change / k, u.group) : dash(),
                               formatLimit(v.limit, u.group),
                               verdictText(v, sigmaFails, changeFails)};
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
  const QString note = Report::tr(
      "1-sigma: the filter covariance after the first complete pass. Change: estimate minus the unit's "
      "active "
      "parameter set before this session. Limit: σ maximum 1-sigma, |Δ| maximum change (user units "
      "of the row). FAIL σ: the 1-sigma exceeds its limit; FAIL Δ: the change exceeds its limit; "
      "the "
      "exceeding value is printed in bold red.");
  d.y += d.text(kLeft, d.y, kContentW, 40.0, note, Document::font(7), kGrey,
                Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += 2.0;
}

void signatureBlock(Document& d, const ReportData& r) {
  d.heading(Report::tr("Sign-off"));
  const double w = (kContentW - 2 * 6.0) / 3.0, h = 27.0;
  const QString roles[3] = {Report::tr("Calibrated by"), Report::tr("Checked by (quality)"),
                            Report::tr("Released by")};
  for (int i = 0; i < 3; ++i) {
    const double x = kLeft + i * (w + 6.0);
    d.painter().setPen(QPen(kRule, d.px(0.25)));
    d.painter().setBrush(Qt::NoBrush);
    d.painter().drawRect(d.rect(x, d.y, w, h));
    d.text(x + 2.0, d.y + 1.0, w - 4.0, 4.5, roles[i], Document::font(7.8, true), kInk);
    d.text(x + 2.0, d.y + 6.0, w - 4.0, 4.5, Report::tr("Name: ") + (i == 0 ? r.operatorName : QString()),
           Document::font(7.8), kInk, Qt::AlignLeft | Qt::AlignVCenter);
    d.text(x + 2.0, d.y + 13.0, w - 4.0, 4.5, Report::tr("Signature:"), Document::font(7.8), kGrey);
    d.line(x + 17.0, d.y + 17.0, x + w - 3.0, d.y + 17.0);
    d.text(x + 2.0, d.y + 20.5, w - 4.0, 4.5, Report::tr("Date:"), Document::font(7.8), kGrey);
    d.line(x + 17.0, d.y + 24.5, x + w - 3.0, d.y + 24.5);
  }
  d.y += h + 2.0;
}

void figureBlock(Document& d, const ReportData& r, const ConvergenceFigure& fig, int number, double height) {
  d.heading(Report::tr("Figure %1. Convergence: %2").arg(number).arg(fig.caption.toLower()));
  const double captionH = 5.0;
  const double each = (height - captionH - 12.0) / static_cast<double>(fig.plots.size());
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
  for (const auto& [title, params] : fig.plots) {
    ConvergencePlot plot(r.result->history, params, title);
    plot.setBaseFontSize(7.0);
    // Qwt lays the plot out in screen pixels and scales the painter to the page (96 dpi here).
    const QRectF target = d.rect(kLeft, d.y, kContentW, each - 2.0);
    plot.resize(static_cast<int>(kContentW / 25.4 * 96.0), static_cast<int>((each - 2.0) / 25.4 * 96.0));
    plot.replot();
    renderer.render(&plot, &d.painter(), target);
    d.y += each;
  }
  d.text(
      kLeft, d.y, kContentW, captionH,
      Report::tr("Estimate and ±1-sigma band over data time; solid: forward pass, dotted: reverse "
                 "pass (backtracking runs the reverse pass first, from the end of the data to its start)."),
      Document::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += captionH + 2.0;
}

// Every report: A4 portrait at 300 dpi, no printer margins (the pages draw their own).
void setUpA4(QPdfWriter& writer, const QString& title, const QString& creator) {
  writer.setResolution(300);
  writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
  writer.setTitle(title);
  writer.setCreator(creator);
}

// What the page header and footer of a report other than the acceptance report show.
ReportData pageFrame(const QString& unitSerial, const QString& softwareVersion, const QDateTime& createdUtc) {
  ReportData frame;
  frame.unitSerial = unitSerial;
  frame.softwareVersion = softwareVersion;
  frame.createdUtc = createdUtc;
  return frame;
}

// After the writer is gone: an empty string when the file is there, else why not.
QString writtenOrError(const QString& filename) {
  if (!QFileInfo(filename).isFile() || QFileInfo(filename).size() == 0)
    return QStringLiteral("%1: cannot write").arg(filename);
  return {};
}

}  // namespace

QString schemeText(Scheme scheme, int rounds) {
  return scheme == Scheme::Backtracking ? Report::tr("backtracking, %n round(s)", nullptr, rounds)
                                        : Report::tr("traditional (one forward pass)");
}

QString paramGroupTitle(ParamGroup group) {
  switch (group) {
    case ParamGroup::GyroScale:
      return Report::tr("Gyro scale factor");
    case ParamGroup::GyroMisalignment:
      return Report::tr("Gyro misalignment");
    case ParamGroup::GyroBias:
      return Report::tr("Gyro bias");
    case ParamGroup::AccelScale:
      return Report::tr("Accelerometer scale factor");
    case ParamGroup::AccelMisalignment:
      return Report::tr("Accelerometer misalignment");
    case ParamGroup::AccelQuadratic:
      return Report::tr("Accelerometer quadratic term");
    case ParamGroup::InnerLever:
      return Report::tr("Inner lever arm");
    case ParamGroup::AccelBias:
      return Report::tr("Accelerometer bias");
    case ParamGroup::OuterLever:
      return Report::tr("Outer lever arm");
  }
  return {};
}

std::vector<int> table4Order() {
  const ParamGroup order[] = {
      ParamGroup::GyroBias,       ParamGroup::GyroScale,  ParamGroup::GyroMisalignment,
      ParamGroup::AccelBias,      ParamGroup::AccelScale, ParamGroup::AccelMisalignment,
      ParamGroup::AccelQuadratic, ParamGroup::InnerLever, ParamGroup::OuterLever};
  std::vector<int> rows;
  for (ParamGroup g : order)
    for (int i = 0; i < kNumCalibParams; ++i)
      if (calib_param_units()[i].group == g) rows.push_back(i);
  return rows;
}

QString formatLimit(const ParamLimit& l, ParamGroup g) {
  const double k = param_group_unit(g).si_per_unit;
  QStringList parts;
  if (l.max_sigma) parts << QStringLiteral("\u03c3 \u2264 ") + QString::number(*l.max_sigma / k, 'g', 6);
  if (l.max_change) parts << QStringLiteral("|\u0394| \u2264 ") + QString::number(*l.max_change / k, 'g', 6);
  return parts.isEmpty() ? QStringLiteral("\u2014") : parts.join(QStringLiteral("; "));
}

QString formatUserValue(double value_user, ParamGroup group) {
  const int decimals = group == ParamGroup::GyroBias ? 5 : 3;
  QString s = QString::number(value_user, 'f', decimals);
  if (s.startsWith(QLatin1Char('-')) && s.count(QLatin1Char('0')) == s.size() - 2)
    s.remove(0, 1);  // "-0.000"
  return s;
}

QString writeReportPdf(const ReportData& r, const QString& filename) {
  if (!r.result) return QStringLiteral("%1: no calibration result to report").arg(filename);
  QPdfWriter writer(filename);
  setUpA4(writer, Report::tr("IMU calibration acceptance report, unit ") + r.unitSerial, r.softwareVersion);

  // Page 1 holds the header and the first path rows; long paths continue on pages of their own.
  const std::size_t pathRows = r.path.steps.size() + 1;
  constexpr std::size_t kFirstPageRows = 20, kRowsPerPage = 48;
  const std::size_t extraPathPages =
      pathRows > kFirstPageRows ? (pathRows - kFirstPageRows + kRowsPerPage - 1) / kRowsPerPage : 0;
  const int pages = 1 + static_cast<int>(extraPathPages) + 1 + 2 + 1;
  {
    Document d(writer, r, pages);
    if (!d.ok()) return QStringLiteral("%1: cannot write").arg(filename);
    d.text(kLeft, d.y, kContentW, 9.0, Report::tr("IMU calibration acceptance report"),
           Document::font(18, true));
    d.y += 9.5;
    d.text(kLeft, d.y, kContentW, 5.0,
           Report::tr(
               "Dual-axis RINS self-calibration, 39-state Kalman filter (Li et al., Sensors 2022, 22, 5036)"),
           Document::font(8.5), kGrey);
    d.y += 8.0;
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
  }
  return writtenOrError(filename);
}

namespace {

void verificationPlot(Document& d, const VerificationReportData& r, VerificationPlot::Quantity quantity,
                      double height) {
  VerificationPlot plot(*r.compensated, *r.uncompensated, quantity);
  setPlotFontSize(plot, 7.0);
  const QRectF target = d.rect(kLeft, d.y, kContentW, height);
  plot.resize(static_cast<int>(kContentW / 25.4 * 96.0), static_cast<int>(height / 25.4 * 96.0));
  plot.replot();
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
  renderer.render(&plot, &d.painter(), target);
  d.y += height + 1.0;
}

void verificationFigures(Document& d, const VerificationReportData& r) {
  d.heading(Report::tr("Figures"));
  const std::vector<Column> cols = {{Report::tr("Figure"), 86.0, Qt::AlignLeft},
                                    {Report::tr("With the parameters"), 44.0, Qt::AlignRight},
                                    {Report::tr("Uncompensated"), 44.0, Qt::AlignRight}};
  const double rowH = 4.8;
  d.tableHeader(cols, rowH);
  const VerificationSummary &c = r.compensated->summary, &u = r.uncompensated->summary;
  const auto row = [&](const QString& what, double a, double b, int decimals) {
    d.tableRow(cols, {what, number(a, decimals), number(b, decimals)}, rowH, Document::font(8));
  };
  row(Report::tr("Radial error growth (nmi/h)"), units::to_nmi_per_h(c.drift_m_s),
      units::to_nmi_per_h(u.drift_m_s), 4);
  row(Report::tr("Noise-limited expectation, RMS (nmi/h)"), units::to_nmi_per_h(c.predicted_drift_m_s),
      units::to_nmi_per_h(u.predicted_drift_m_s), 4);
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
                        "the fine alignment and the sensor white noise predict (propagated covariance). "
                        "Heading against %1.")
                 .arg(r.compensated->attitude_from_log ? Report::tr("the base attitude the log declares")
                                                       : Report::tr("the attitude after the alignment")),
             Document::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
  d.y += used + 1.0;
}

}  // namespace

QString writeVerificationPdf(const VerificationReportData& r, const QString& filename) {
  if (!r.compensated || !r.uncompensated)
    return QStringLiteral("%1: no verification to report").arg(filename);
  QPdfWriter writer(filename);
  setUpA4(writer, Report::tr("Verification by free inertial navigation, unit ") + r.unitSerial,
          r.softwareVersion);
  // The page header and footer of the acceptance report.
  const ReportData frame = pageFrame(r.unitSerial, r.softwareVersion, r.createdUtc);
  {
    Document d(writer, frame, 1, Report::tr("verification by free inertial navigation"));
    if (!d.ok()) return QStringLiteral("%1: cannot write").arg(filename);
    d.text(kLeft, d.y, kContentW, 9.0, Report::tr("Verification by free inertial navigation"),
           Document::font(18, true));
    d.y += 9.5;
    d.text(kLeft, d.y, kContentW, 5.0,
           Report::tr("Fine alignment on the initial static dwell, then free inertial navigation with "
                      "rotation modulation"),
           Document::font(8.5), kGrey);
    d.y += 8.0;
    const double drift = units::to_nmi_per_h(r.compensated->summary.drift_m_s);
    banner(d, r.verdict.passed,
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
        {Report::tr("Duration"),
         hms(r.durationS) + Report::tr(" at ") + number(r.rateHz, 0) + Report::tr(" Hz")},
        {Report::tr("Alignment"),
         Report::tr("%1 s static; heading 1-sigma %2 arcsec, level %3 arcsec")
             .arg(number(r.compensated->alignment_s, 1))
             .arg(number(units::to_arcsec(r.compensated->alignment_heading_sigma_rad), 1))
             .arg(number(units::to_arcsec(r.compensated->alignment_level_sigma_rad), 2))},
        {Report::tr("Free navigation"), hms(r.compensated->summary.navigation_s)},
        {Report::tr("Sensor noise"),
         Report::tr("ARW %1 deg/√h (%2), VRW %3 ug/√Hz (%4), for the noise-limited expectation")
             .arg(number(units::to_deg_per_sqrt_h(r.compensated->noise.gyro_arw_rad_sqrt_s), 5))
             .arg(noiseOriginText(r.compensated->noise.gyro_origin))
             .arg(number(units::to_ug_per_sqrt_hz(r.compensated->noise.accel_vrw_m_s_sqrt_s), 1))
             .arg(noiseOriginText(r.compensated->noise.accel_origin))},
    };
    const double rowH = 4.7;
    for (const auto& [k, v] : rows) {
      d.text(kLeft, d.y, 34.0, rowH, k, Document::font(8.5, true), kGrey, Qt::AlignLeft | Qt::AlignTop);
      d.text(kLeft + 36.0, d.y, kContentW - 36.0, rowH, v, Document::font(8.5), kInk,
             Qt::AlignLeft | Qt::AlignTop);
      d.y += rowH;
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

QString writeUnitHistoryPdf(const UnitHistoryReportData& r, const QString& filename) {
  if (!r.history || r.history->history.sessions.empty())
    return QStringLiteral("%1: no sessions to report").arg(filename);
  const UnitHistory& h = r.history->history;
  QPdfWriter writer(filename);
  setUpA4(writer, Report::tr("Unit history, unit %1").arg(r.unitSerial), r.softwareVersion);
  const ReportData frame = pageFrame(r.unitSerial, r.softwareVersion, r.createdUtc);
  constexpr int kPlotsPerPage = 8;  // two columns of four
  const int pages = 1 + (kNumCalibParams + kPlotsPerPage - 1) / kPlotsPerPage;
  {
    Document d(writer, frame, pages, Report::tr("unit history"));
    if (!d.ok()) return QStringLiteral("%1: cannot write").arg(filename);
    d.text(kLeft, d.y, kContentW, 9.0, Report::tr("Unit history"), Document::font(18, true));
    d.y += 9.5;
    int accepted = 0;
    for (const UnitSession& u : h.sessions) accepted += u.accepted;
    const auto day = [](double t) {
      return QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(t * 1000.0), Qt::UTC)
          .toString(QStringLiteral("yyyy-MM-dd"));
    };
    d.text(kLeft, d.y, kContentW, 5.0,
           Report::tr("Unit %1: %2 session(s), %3 accepted, %4 to %5. Archive: %6")
               .arg(r.unitSerial)
               .arg(h.sessions.size())
               .arg(accepted)
               .arg(day(h.sessions.front().time_s), day(h.sessions.back().time_s), r.archiveName),
           Document::font(8.5), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
    d.y += 8.0;
    d.heading(Report::tr("Repeatability over the accepted sessions"));
    const std::vector<Column> cols = {{Report::tr("Parameter"), 36.0, Qt::AlignLeft},
                                      {Report::tr("Unit"), 13.0, Qt::AlignLeft},
                                      {QStringLiteral("n"), 8.0, Qt::AlignRight},
                                      {Report::tr("Mean"), 21.0, Qt::AlignRight},
                                      {Report::tr("Std. dev."), 19.0, Qt::AlignRight},
                                      {Report::tr("Mean 1σ"), 19.0, Qt::AlignRight},
                                      {Report::tr("Std. dev. / 1σ"), 24.0, Qt::AlignRight},
                                      {Report::tr("Outliers (session)"), kContentW - 140.0, Qt::AlignLeft}};
    const double rowH = 4.3;
    d.tableHeader(cols, rowH);
    for (int p = 0; p < kNumCalibParams; ++p) {
      const Repeatability& rep = h.parameters[p];
      const double k = calib_param_units()[p].si_per_unit;
      QStringList outliers;
      for (int i : rep.outliers) outliers << QString::fromStdString(h.sessions[i].label);
      if (!rep.outliers.empty()) d.fill(kLeft, d.y, kContentW, rowH, kFailFill);
      d.tableRow(
          cols,
          {QString::fromLatin1(calib_param_names()[p]), QString::fromLatin1(calib_param_units()[p].unit),
           QString::number(rep.sessions), QString::number(rep.mean / k, 'g', 6),
           QString::number(rep.sd / k, 'g', 4), QString::number(rep.mean_sigma / k, 'g', 4),
           number(rep.ratio, 2), outliers.join(QStringLiteral(", "))},
          rowH, Document::font(7.5));
    }
    d.line(kLeft, d.y, kLeft + kContentW, d.y);
    d.y += 1.0;
    const double used = d.text(
        kLeft, d.y, kContentW, 16.0,
        Report::tr("Over the accepted sessions with a 1-sigma, outliers left out. Std. dev.: the sample "
                   "standard deviation of the estimates; mean 1σ: the RMS of the sigmas the sessions "
                   "claimed. Their ratio near 1 says the sigmas are honest and the unit stable; well above "
                   "1, the unit drifts between sessions or the filter is optimistic. An outlier lies more "
                   "than %1 robust standard deviations (1.4826 x the median absolute deviation, never less "
                   "than its own sigma) from the median.")
            .arg(kOutlierZ),
        Document::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
    d.y += used + 1.0;
    const double cellW = kContentW / 2.0, cellH = (kPageH - kTop - kBottom - 14.0) / 4.0;
    for (int p = 0; p < kNumCalibParams; ++p) {
      if (p % kPlotsPerPage == 0) d.newPage();
      const int slot = p % kPlotsPerPage;
      UnitHistoryPlot plot(h, p);
      setPlotFontSize(plot, 6.5);
      plot.resize(static_cast<int>(cellW / 25.4 * 96.0), static_cast<int>(cellH / 25.4 * 96.0));
      plot.replot();
      QwtPlotRenderer renderer;
      renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
      renderer.render(&plot, &d.painter(),
                      d.rect(kLeft + (slot % 2) * cellW, d.y + (slot / 2) * cellH, cellW - 2.0, cellH - 2.0));
    }
  }
  return writtenOrError(filename);
}

}  // namespace rinscal::report
