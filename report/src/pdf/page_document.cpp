#include "page_document.h"

#include <qwt_plot.h>
#include <qwt_plot_renderer.h>

#include <QFileInfo>
#include <QGuiApplication>
#include <QPageLayout>
#include <QPageSize>

#include "report_text.h"
#include "value_text.h"

namespace rinscal::report {
namespace {

const char* const kFontFamily = "DejaVu Sans";

}  // namespace

void setUpA4(QPdfWriter& writer, const QString& title, const QString& creator) {
  writer.setResolution(300);
  writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
  writer.setTitle(title);
  writer.setCreator(creator);
}

PageDocument::PageDocument(QPdfWriter& writer, PageFrame frame, int pages)
    : writer_(writer), frame_(std::move(frame)), pages_(pages), painter_(&writer) {
  scale_ = writer.resolution() / 25.4;
  if (!painter_.isActive()) return;  // cannot write the file: ok() says so
  painter_.setRenderHint(QPainter::Antialiasing, true);
  painter_.setRenderHint(QPainter::TextAntialiasing, true);
  beginPage();
}

PageDocument::~PageDocument() {
  if (painter_.isActive()) finishPage();
}

QFont PageDocument::font(double points, bool bold, bool mono) {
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

double PageDocument::text(double x, double y, double w, double h, const QString& s, const QFont& f,
                          const QColor& c, int flags) {
  painter_.setFont(f);
  painter_.setPen(c);
  QRectF used;
  painter_.drawText(rect(x, y, w, h), flags, s, &used);
  return used.height() / scale_;
}

void PageDocument::line(double x0, double y0, double x1, double y1, const QColor& c, double width_mm) {
  painter_.setPen(QPen(c, px(width_mm)));
  painter_.drawLine(QPointF(px(x0), px(y0)), QPointF(px(x1), px(y1)));
}

void PageDocument::fill(double x, double y, double w, double h, const QColor& c) {
  painter_.fillRect(rect(x, y, w, h), c);
}

void PageDocument::plot(QwtPlot& plot, double x, double y, double w, double h) {
  plot.resize(static_cast<int>(w / 25.4 * 96.0), static_cast<int>(h / 25.4 * 96.0));
  plot.replot();
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
  renderer.render(&plot, &painter_, rect(x, y, w, h));
}

void PageDocument::title(const QString& title, const QString& subtitle) {
  text(kLeft, y, kContentW, 9.0, title, font(18, true));
  y += 9.5;
  if (subtitle.isEmpty()) return;
  text(kLeft, y, kContentW, 5.0, subtitle, font(8.5), kGrey);
  y += 8.0;
}

void PageDocument::heading(const QString& s) {
  y += 3.0;
  text(kLeft, y, kContentW, 6.0, s, font(11.5, true));
  y += 6.5;
  line(kLeft, y, kLeft + kContentW, y, kInk, 0.3);
  y += 2.0;
}

void PageDocument::banner(bool ok, const QString& detail, const QString& note) {
  // Each line of detail after the first (a stand certificate that is not valid) widens the banner.
  const double more = 4.2 * static_cast<double>(detail.count(QLatin1Char('\n')));
  const double h = 17.0 + more;
  fill(kLeft, y, kContentW, h, ok ? kPassFill : kFailFill);
  painter_.setPen(QPen(ok ? kPassInk : kFailInk, px(0.5)));
  painter_.setBrush(Qt::NoBrush);
  painter_.drawRect(rect(kLeft, y, kContentW, h));
  text(kLeft + 5.0, y + 1.5, 70.0, 9.0, ok ? Report::tr("ACCEPTED") : Report::tr("REJECTED"), font(17, true),
       ok ? kPassInk : kFailInk);
  text(kLeft + 5.0, y + 10.0, kContentW - 10.0, 5.5 + more, Report::tr("Overall verdict: ") + detail,
       font(8.5), kInk);
  text(kLeft + 75.0, y + 1.5, kContentW - 80.0, 9.0, note, font(8), kGrey, Qt::AlignRight | Qt::AlignVCenter);
  y += h + 2.0;
}

void PageDocument::tableHeader(const std::vector<Column>& cols, double rowH) {
  fill(kLeft, y, kContentW, rowH, kHeadFill);
  double x = kLeft;
  for (const Column& c : cols) {
    text(x + 1.2, y, c.width - 2.4, rowH, c.caption, font(7.5, true), kInk, int(c.align | Qt::AlignVCenter));
    x += c.width;
  }
  y += rowH;
  line(kLeft, y, kLeft + kContentW, y, kInk, 0.25);
}

void PageDocument::tableRow(const std::vector<Column>& cols, const QStringList& cells, double rowH,
                            const QFont& f) {
  double x = kLeft;
  for (std::size_t c = 0; c < cols.size(); ++c) {
    text(x + 1.2, y, cols[c].width - 2.4, rowH, cells[static_cast<int>(c)], f, kInk,
         int(cols[c].align | Qt::AlignVCenter));
    x += cols[c].width;
  }
  y += rowH;
}

void PageDocument::newPage() {
  finishPage();
  writer_.newPage();
  ++page_;
  beginPage();
}

void PageDocument::beginPage() {
  y = kTop;
  text(kLeft, y, kContentW * 0.6, 4.5, QStringLiteral("RINScal \u00b7 ") + frame_.title, font(7.5), kGrey);
  text(kLeft + kContentW * 0.4, y, kContentW * 0.6, 4.5, Report::tr("Unit %1").arg(frame_.unitSerial),
       font(7.5), kGrey, Qt::AlignRight | Qt::AlignVCenter);
  y += 5.0;
  line(kLeft, y, kLeft + kContentW, y);
  y += 4.0;
}

void PageDocument::finishPage() {
  const double fy = kPageH - kBottom;
  line(kLeft, fy - 1.0, kLeft + kContentW, fy - 1.0);
  text(kLeft, fy, kContentW * 0.75, 4.5,
       Report::tr("%1 · generated %2").arg(frame_.softwareVersion, dateTimeText(frame_.createdUtc)), font(7),
       kGrey);
  text(kLeft + kContentW * 0.5, fy, kContentW * 0.5, 4.5, Report::tr("Page %1 of %2").arg(page_).arg(pages_),
       font(7), kGrey, Qt::AlignRight | Qt::AlignVCenter);
}

QString writtenOrError(const QString& filename) {
  if (!QFileInfo(filename).isFile() || QFileInfo(filename).size() == 0)
    return QStringLiteral("%1: cannot write").arg(filename);
  return {};
}

}  // namespace rinscal::report
