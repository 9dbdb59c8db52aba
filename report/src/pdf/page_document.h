#pragma once
// The A4 pages every PDF report draws on: the writer's set-up, the page frame
// (a header naming the report and the unit, a footer with the software, the
// time and the page number), drawing in millimetres, and the check that the
// file was written. Text is drawn as plain text, never markup.

#include <QColor>
#include <QDateTime>
#include <QFont>
#include <QPainter>
#include <QPdfWriter>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <vector>

class QwtPlot;

namespace rinscal::report {

inline constexpr double kPageW = 210.0, kPageH = 297.0;  // A4, mm
inline constexpr double kLeft = 18.0, kRight = 18.0, kTop = 14.0, kBottom = 14.0;
inline constexpr double kContentW = kPageW - kLeft - kRight;

inline const QColor kInk(0x20, 0x20, 0x20), kGrey(0x6b, 0x6b, 0x6b), kRule(0xb0, 0xb0, 0xb0),
    kHeadFill(0xe9, 0xec, 0xef), kGroupFill(0xf5, 0xf6, 0xf7);
inline const QColor kPassInk(0x1b, 0x6e, 0x2e), kPassFill(0xe3, 0xf2, 0xe6), kFailInk(0xa3, 0x16, 0x16),
    kFailFill(0xfb, 0xe3, 0xe3);

// A column of a table: caption, width (mm) and alignment.
struct Column {
  QString caption;
  double width;
  Qt::Alignment align;
};

// What the header and the footer of every page show.
struct PageFrame {
  QString title;  // in the header, after "RINScal · "
  QString unitSerial, softwareVersion;
  QDateTime createdUtc;
};

// A4 portrait at 300 dpi, no printer margins (the pages draw their own);
// title and creator go into the PDF's metadata. Before the first page.
void setUpA4(QPdfWriter& writer, const QString& title, const QString& creator);

// Draws on A4 pages in millimetres; keeps the page count for the footer.
class PageDocument {
 public:
  PageDocument(QPdfWriter& writer, PageFrame frame, int pages);
  ~PageDocument();

  // False when the file cannot be written.
  bool ok() const { return painter_.isActive(); }
  QPainter& painter() { return painter_; }
  double px(double mm) const { return mm * scale_; }
  QRectF rect(double x, double y, double w, double h) const { return {px(x), px(y), px(w), px(h)}; }
  double y = kTop;  // where the next block starts (mm)

  static QFont font(double points, bool bold = false, bool mono = false);

  // Plain text (never markup) in a box; returns the height used (mm).
  double text(double x, double y, double w, double h, const QString& s, const QFont& f,
              const QColor& c = kInk, int flags = Qt::AlignLeft | Qt::AlignVCenter);
  void line(double x0, double y0, double x1, double y1, const QColor& c = kRule, double width_mm = 0.2);
  void fill(double x, double y, double w, double h, const QColor& c);
  // A plot in a box (mm), as vectors. Qwt lays the plot out in screen
  // pixels (96 dpi here) and scales the painter to the page.
  void plot(QwtPlot& plot, double x, double y, double w, double h);

  // The report's title at the top of its first page and, when given, a grey
  // line under it saying what was done; advances y.
  void title(const QString& title, const QString& subtitle = QString());
  // A section heading with a rule under it; advances y.
  void heading(const QString& s);
  // A verdict banner: colour AND the word, a line of detail under it, and a
  // grey note on the right; advances y.
  void banner(bool ok, const QString& detail, const QString& note);
  // A table's header row; advances y.
  void tableHeader(const std::vector<Column>& cols, double rowH);
  // One row of plain cells, each in its column's alignment; advances y.
  void tableRow(const std::vector<Column>& cols, const QStringList& cells, double rowH, const QFont& f);

  void newPage();

 private:
  void beginPage();
  void finishPage();

  QPdfWriter& writer_;
  PageFrame frame_;
  int pages_;
  QPainter painter_;
  double scale_ = 1.0;  // device pixels per mm
  int page_ = 1;
};

// After the writer is gone: an empty string when the file is there, else why not.
QString writtenOrError(const QString& filename);

}  // namespace rinscal::report
