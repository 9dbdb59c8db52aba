#include "rinscal/report/unit_history_report.h"

#include <vector>

#include "page_document.h"
#include "report_text.h"
#include "rinscal/report/convergence_plot.h"
#include "rinscal/report/unit_history_plot.h"
#include "value_text.h"

namespace rinscal::report {

QString writeUnitHistoryPdf(const UnitHistoryReportData& r, const QString& filename) {
  if (!r.history || r.history->history.sessions.empty())
    return QStringLiteral("%1: no sessions to report").arg(filename);
  const UnitHistory& h = r.history->history;
  QPdfWriter writer(filename);
  setUpA4(writer, Report::tr("Unit history, unit %1").arg(r.unitSerial), r.softwareVersion);
  constexpr int kPlotsPerPage = 8;  // two columns of four
  const int pages = 1 + (kNumCalibParams + kPlotsPerPage - 1) / kPlotsPerPage;
  {
    PageDocument d(writer, {Report::tr("unit history"), r.unitSerial, r.softwareVersion, r.createdUtc},
                   pages);
    if (!d.ok()) return QStringLiteral("%1: cannot write").arg(filename);
    d.title(Report::tr("Unit history"));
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
           PageDocument::font(8.5), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
    d.y += 8.0;
    d.heading(Report::tr("Repeatability over the accepted sessions"));
    const std::vector<Column> cols = {{Report::tr("Parameter"), 33.0, Qt::AlignLeft},
                                      {Report::tr("Unit"), 12.0, Qt::AlignLeft},
                                      {QStringLiteral("n"), 6.0, Qt::AlignRight},
                                      {Report::tr("Mean"), 16.0, Qt::AlignRight},
                                      {Report::tr("Std. dev."), 17.0, Qt::AlignRight},
                                      {Report::tr("Mean 1σ"), 17.0, Qt::AlignRight},
                                      {Report::tr("Std. dev. / 1σ"), 24.0, Qt::AlignRight},
                                      {Report::tr("Outliers"), 14.0, Qt::AlignLeft},
                                      {Report::tr("Flagged by the chart"), kContentW - 139.0, Qt::AlignLeft}};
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
           number(rep.ratio, 2), outliers.join(QStringLiteral(", ")), flaggedSessionsText(h, p)},
          rowH, PageDocument::font(7.5));
    }
    d.line(kLeft, d.y, kLeft + kContentW, d.y);
    d.y += 1.0;
    const double used = d.text(
        kLeft, d.y, kContentW, 30.0,
        Report::tr("Over the accepted sessions with a 1-sigma, outliers left out. Std. dev.: the sample "
                   "standard deviation of the estimates; mean 1σ: the RMS of the sigmas the sessions "
                   "claimed. Their ratio near 1 says the sigmas are honest and the unit stable; well above "
                   "1, the unit drifts between sessions or the filter is optimistic. An outlier lies more "
                   "than %1 robust standard deviations (1.4826 x the median absolute deviation, never less "
                   "than its own sigma) from the median. Outliers and flagged: session ids. Flagged: the "
                   "sessions that broke a rule of the parameter's control chart, an individuals chart with "
                   "its centre and 3σ limits from the first %2 accepted sessions (their mean, and for sigma "
                   "the larger of their mean moving range / 1.128 and the RMS of their 1σ) and an EWMA (λ "
                   "%3, L %4); the rules: 1 beyond 3σ, 2 of 3 beyond 2σ, 4 of 5 beyond 1σ (same side), 8 in "
                   "a row on one side, 6 in a row trending, the EWMA beyond its limit. The plots ring the "
                   "flagged points. The rules are designed for one chart: a stable unit's chart of 20 "
                   "sessions is flagged somewhere in 22 % of parameters, so nearly every unit of 30 "
                   "parameters shows a flag (docs/control-charts.md). A flag asks for a look at its "
                   "parameter; a run of them, or rule 1 at several sessions, for action.")
            .arg(kOutlierZ)
            .arg(kControlBaseline)
            .arg(kEwmaLambda)
            .arg(kEwmaL),
        PageDocument::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
    d.y += used + 1.0;
    const double cellW = kContentW / 2.0, cellH = (kPageH - kTop - kBottom - 14.0) / 4.0;
    for (int p = 0; p < kNumCalibParams; ++p) {
      if (p % kPlotsPerPage == 0) d.newPage();
      const int slot = p % kPlotsPerPage;
      UnitHistoryPlot plot(h, p);
      setPlotFontSize(plot, 6.5);
      d.plot(plot, kLeft + (slot % 2) * cellW, d.y + (slot / 2) * cellH, cellW - 2.0, cellH - 2.0);
    }
  }
  return writtenOrError(filename);
}

}  // namespace rinscal::report
