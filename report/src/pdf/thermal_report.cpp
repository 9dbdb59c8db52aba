#include "rinscal/report/thermal_report.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "page_document.h"
#include "report_text.h"
#include "rinscal/report/convergence_plot.h"
#include "rinscal/report/language.h"
#include "rinscal/report/thermal_plot.h"
#include "value_text.h"

namespace rinscal::report {
namespace {

QString directionText(ThermalDirection d) {
  switch (d) {
    case ThermalDirection::Heating:
      return Report::tr("heating");
    case ThermalDirection::Cooling:
      return Report::tr("cooling");
    case ThermalDirection::Unknown:
      break;
  }
  return Report::tr("unknown", "the direction of a session's temperature");
}

QString significant(double v, int digits) {
  return std::isfinite(v) ? QString::number(v, 'g', digits) : dash();
}

// Rows a list may take on the first page; the rest are counted, and are in
// the rinscal-thermal/1 file.
constexpr int kMaxSessionRows = 24, kMaxOutlierRows = 8, kMaxHysteresisRows = 8;

void more(PageDocument& d, int shown, int total) {
  if (total <= shown) return;
  d.text(kLeft, d.y, kContentW, 4.5, Report::tr("… and %1 more.").arg(total - shown), PageDocument::font(7),
         kGrey);
  d.y += 4.5;
}

}  // namespace

const std::array<int, 12>& thermal_main_parameters() {
  static const std::array<int, 12> p = [] {
    std::array<int, 12> out{};
    const char* names[] = {"gyro.bias.x",  "gyro.bias.y",   "gyro.bias.z",   "gyro.scale.x",
                           "gyro.scale.y", "gyro.scale.z",  "accel.bias.x",  "accel.bias.y",
                           "accel.bias.z", "accel.scale.x", "accel.scale.y", "accel.scale.z"};
    const auto& all = calib_param_names();
    for (int i = 0; i < 12; ++i)
      out[i] = static_cast<int>(
          std::find_if(all.begin(), all.end(), [&](const char* n) { return QLatin1String(n) == names[i]; }) -
          all.begin());
    return out;
  }();
  return p;
}

QString writeThermalPdf(const ThermalReportData& r, const QString& filename) {
  if (!r.campaign || !r.campaign->fit)
    return QStringLiteral("%1: no thermal model to report: %2")
        .arg(filename, r.campaign ? r.campaign->whyNoFit : QStringLiteral("no campaign"));
  const db::ThermalCampaign& c = *r.campaign;
  const ThermalFit& fit = *c.fit;
  const ThermalModel& m = fit.model;
  QPdfWriter writer(filename);
  setUpA4(writer, Report::tr("Thermal model, unit %1").arg(r.unitSerial), r.softwareVersion);
  constexpr int kPlotsPerPage = 6;  // two columns of three
  const int plotPages =
      (static_cast<int>(thermal_main_parameters().size()) + kPlotsPerPage - 1) / kPlotsPerPage;
  {
    PageDocument d(writer, {Report::tr("thermal model"), r.unitSerial, r.softwareVersion, r.createdUtc},
                   2 + plotPages);
    if (!d.ok()) return QStringLiteral("%1: cannot write").arg(filename);
    const double rowH = 4.3;
    const QFont cell = PageDocument::font(7.5);

    // Page 1: the campaign.
    d.title(Report::tr("Thermal model"));
    int heating = 0, cooling = 0;
    for (const ThermalFitSession& s : fit.sessions) {
      heating += s.direction == ThermalDirection::Heating;
      cooling += s.direction == ThermalDirection::Cooling;
    }
    QStringList summary{
        Report::tr("Unit %1: %2 accepted session(s) from %3 to %4 °C (%5 heating, %6 cooling), "
                   "reference %7 °C.")
            .arg(r.unitSerial)
            .arg(c.inputs.size())
            .arg(number(m.min_c, 1), number(m.max_c, 1))
            .arg(heating)
            .arg(cooling)
            .arg(number(m.coefficients.reference_c, 1))};
    if (c.withoutTemperature > 0)
      summary << Report::tr("%n accepted session(s) without a temperature left out.", nullptr,
                            c.withoutTemperature);
    if (c.withoutSigma > 0)
      summary << Report::tr("%n accepted session(s) without a sigma left out.", nullptr, c.withoutSigma);
    summary << Report::tr("Archive: %1").arg(r.archiveName);
    d.y += d.text(kLeft, d.y, kContentW, 10.0, joinSentences(summary), PageDocument::font(8.5), kGrey,
                  Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap) +
           2.0;
    d.heading(Report::tr("Campaign"));
    const std::vector<Column> sessionCols = {{Report::tr("Session"), 18.0, Qt::AlignLeft},
                                             {Report::tr("Started (UTC)"), 36.0, Qt::AlignLeft},
                                             {Report::tr("Station"), 30.0, Qt::AlignLeft},
                                             {Report::tr("Mean (°C)"), 20.0, Qt::AlignRight},
                                             {Report::tr("Span (°C)"), 20.0, Qt::AlignRight},
                                             {Report::tr("Rate (°C/h)"), 22.0, Qt::AlignRight},
                                             {Report::tr("Direction"), kContentW - 146.0, Qt::AlignLeft}};
    d.tableHeader(sessionCols, rowH);
    const int nSessions = static_cast<int>(fit.sessions.size());
    for (int i = 0; i < std::min(nSessions, kMaxSessionRows); ++i) {
      const SessionTemperature& t = c.inputs[i].temperature;
      d.tableRow(sessionCols,
                 {QString::fromStdString(fit.sessions[i].id),
                  c.sessions[i].startedUtc.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                  c.sessions[i].station, number(t.mean_c, 1), number(t.span_c(), 1),
                  std::isfinite(t.rate_c_per_h) ? number(t.rate_c_per_h, 2) : dash(),
                  directionText(fit.sessions[i].direction)},
                 rowH, cell);
    }
    d.line(kLeft, d.y, kLeft + kContentW, d.y);
    d.y += 1.0;
    more(d, kMaxSessionRows, nSessions);
    d.y += d.text(kLeft, d.y, kContentW, 8.0,
                  Report::tr("A session heats or cools by its own rate where it exceeds %1 °C/h, else by its "
                             "temperature against the previous session's.")
                      .arg(kThermalRateCPerH),
                  PageDocument::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);

    d.heading(Report::tr("Outliers"));
    if (fit.outliers.empty()) {
      d.text(kLeft, d.y, kContentW, 5.0,
             Report::tr("None: every session lies within %1 of its own sigma of the model.")
                 .arg(kThermalOutlierZ),
             cell);
      d.y += 5.5;
    } else {
      const std::vector<Column> cols = {{Report::tr("Session"), 22.0, Qt::AlignLeft},
                                        {Report::tr("Mean (°C)"), 22.0, Qt::AlignRight},
                                        {Report::tr("Parameter"), 50.0, Qt::AlignLeft},
                                        {Report::tr("Residual / 1σ"), 30.0, Qt::AlignRight}};
      d.tableHeader(cols, rowH);
      const int n = static_cast<int>(fit.outliers.size());
      for (int i = 0; i < std::min(n, kMaxOutlierRows); ++i) {
        const ThermalOutlier& o = fit.outliers[i];
        d.tableRow(cols,
                   {QString::fromStdString(fit.sessions[o.session].id),
                    number(fit.sessions[o.session].temperature_c, 1),
                    QString::fromLatin1(thermal_param_names()[o.parameter]), number(o.z, 1)},
                   rowH, cell);
      }
      d.line(kLeft, d.y, kLeft + kContentW, d.y);
      d.y += 1.0;
      more(d, kMaxOutlierRows, n);
    }

    d.heading(Report::tr("Hysteresis"));
    if (fit.hysteresis.empty()) {
      d.text(kLeft, d.y, kContentW, 5.0,
             Report::tr("No heating and cooling session within %1 °C of each other.")
                 .arg(fit.hysteresis_tolerance_c),
             cell);
      d.y += 5.5;
    } else {
      const std::vector<Column> cols = {{Report::tr("Heating"), 30.0, Qt::AlignLeft},
                                        {Report::tr("Cooling"), 30.0, Qt::AlignLeft},
                                        {Report::tr("Largest |z|"), 46.0, Qt::AlignLeft},
                                        {Report::tr("Heating − cooling"), 34.0, Qt::AlignRight},
                                        {QStringLiteral("z"), 16.0, Qt::AlignRight}};
      d.tableHeader(cols, rowH);
      const int n = static_cast<int>(fit.hysteresis.size());
      for (int i = 0; i < std::min(n, kMaxHysteresisRows); ++i) {
        const ThermalHysteresis& h = fit.hysteresis[i];
        int worst = -1;
        for (int p = 0; p < kNumThermalParams; ++p)
          if (std::isfinite(h.z[p]) && (worst < 0 || std::abs(h.z[p]) > std::abs(h.z[worst]))) worst = p;
        const auto at = [&](int s) {
          return QStringLiteral("%1 (%2 °C)")
              .arg(QString::fromStdString(fit.sessions[s].id), number(fit.sessions[s].temperature_c, 1));
        };
        const ThermalParamUnit u = thermal_param_unit(std::max(worst, 0));
        d.tableRow(
            cols,
            {at(h.heating), at(h.cooling),
             worst < 0 ? dash() : QString::fromLatin1(thermal_param_names()[worst]),
             worst < 0 ? dash()
                       : QStringLiteral("%1 %2").arg(significant(h.difference[worst] / u.si_per_unit, 4),
                                                     QString::fromLatin1(u.unit)),
             worst < 0 ? dash() : number(h.z[worst], 1)},
            rowH, cell);
      }
      d.line(kLeft, d.y, kLeft + kContentW, d.y);
      d.y += 1.0;
      more(d, kMaxHysteresisRows, n);
      d.text(kLeft, d.y, kContentW, 8.0,
             Report::tr(
                 "Pairs of a heating and a cooling session within %1 °C: their difference with the model's "
                 "change between the two temperatures taken out, and its z against both sessions' sigmas. "
                 "Every parameter's is in the rinscal-thermal/1 file.")
                 .arg(fit.hysteresis_tolerance_c),
             PageDocument::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);
    }

    // Page 2: the coefficients.
    d.newPage();
    d.heading(Report::tr("Coefficients"));
    d.text(kLeft, d.y, kContentW, 5.0,
           QStringLiteral("p(T) = p(T_ref) + c1 (T − T_ref) + c2 (T − T_ref)², T_ref = %1 °C")
               .arg(number(m.coefficients.reference_c, 1)),
           PageDocument::font(8.5));
    d.y += 6.0;
    const std::vector<Column> cols = {{Report::tr("Parameter"), 33.0, Qt::AlignLeft},
                                      {Report::tr("Unit"), 13.0, Qt::AlignLeft},
                                      {Report::tr("Order"), 11.0, Qt::AlignRight},
                                      {QStringLiteral("p(T_ref)"), 18.0, Qt::AlignRight},
                                      {QStringLiteral("σ"), 13.0, Qt::AlignRight},
                                      {Report::tr("c1 (/°C)"), 18.0, Qt::AlignRight},
                                      {QStringLiteral("σ"), 13.0, Qt::AlignRight},
                                      {Report::tr("c2 (/°C²)"), 17.0, Qt::AlignRight},
                                      {QStringLiteral("σ"), 13.0, Qt::AlignRight},
                                      {QStringLiteral("c2 / σ"), 12.0, Qt::AlignRight},
                                      {QStringLiteral("χ² / dof"), kContentW - 161.0, Qt::AlignRight}};
    d.tableHeader(cols, rowH);
    const ThermalVector ref = thermal_vector(m.at_reference), c1 = thermal_vector(m.coefficients.per_c),
                        c2 = thermal_vector(m.coefficients.per_c2),
                        sRef = thermal_vector(m.sigma_at_reference), s1 = thermal_vector(m.sigma_per_c),
                        s2 = thermal_vector(m.sigma_per_c2);
    for (int p = 0; p < kNumThermalParams; ++p) {
      const ThermalParamUnit u = thermal_param_unit(p);
      const double k = u.si_per_unit;
      const int order = m.order[p];
      const ThermalParameterFit& pf = fit.parameters[p];
      if (order == 0) {
        d.tableRow(cols,
                   {QString::fromLatin1(thermal_param_names()[p]), QString::fromLatin1(u.unit),
                    QStringLiteral("0"), dash(), dash(), dash(), dash(), dash(), dash(), dash(), dash()},
                   rowH, cell);
        continue;
      }
      d.tableRow(
          cols,
          {QString::fromLatin1(thermal_param_names()[p]), QString::fromLatin1(u.unit), QString::number(order),
           significant(ref[p] / k, 6), significant(sRef[p] / k, 3), significant(c1[p] / k, 4),
           significant(s1[p] / k, 3), order == 2 ? significant(c2[p] / k, 4) : dash(),
           order == 2 ? significant(s2[p] / k, 3) : dash(), significant(pf.quadratic_z, 2),
           pf.dof > 0 ? number(pf.chi2 / pf.dof, 2) : dash()},
          rowH, cell);
    }
    d.line(kLeft, d.y, kLeft + kContentW, d.y);
    d.y += 1.0;
    d.text(kLeft, d.y, kContentW, 24.0,
           Report::tr(
               "Each parameter fitted by weighted least squares over the sessions' mean temperatures, "
               "weighted by each session's sigma; c1 in the unit per °C, c2 per °C². Order 2 is kept only "
               "where |c2 / σ| of the quadratic fit exceeds %1 (c2 / σ is that test; — where it was not "
               "tried). Where χ² / dof exceeds 1 the sessions scatter more than their sigmas claim and the "
               "coefficients' sigmas are scaled by its square root. Order 0: not in the model, a "
               "session has no sigma for it. The model holds from %2 to %3 °C; "
               "beyond, it extrapolates.")
               .arg(kThermalQuadraticZ)
               .arg(number(m.min_c, 1), number(m.max_c, 1)),
           PageDocument::font(7), kGrey, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap);

    // The main parameters against temperature.
    const double cellW = kContentW / 2.0, cellH = (kPageH - kTop - kBottom - 14.0) / 3.0;
    const std::array<int, 12>& main = thermal_main_parameters();
    for (int i = 0; i < static_cast<int>(main.size()); ++i) {
      if (i % kPlotsPerPage == 0) d.newPage();
      const int slot = i % kPlotsPerPage;
      ThermalPlot plot(c, main[i]);
      setPlotFontSize(plot, 6.5);
      d.plot(plot, kLeft + (slot % 2) * cellW, d.y + (slot / 2) * cellH, cellW - 2.0, cellH - 2.0);
    }
  }
  return writtenOrError(filename);
}

}  // namespace rinscal::report
